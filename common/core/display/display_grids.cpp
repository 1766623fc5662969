#include "core/display/display_grids.h"

#include <map>
#include <utility>

namespace rad {

namespace {

// The grid of one polygon's elements, or false. Cell (i, j)'s neighbour along i is the cell whose
// first corner is its second, along j the cell whose first corner is its fourth; cell (0, 0) is
// the one whose first corner is no other cell's second or fourth. Scratch per vertex, as it is on
// entry and on return: cellAt -1 (the cell whose first corner it is), followed 0 (some cell's
// second or fourth corner).
bool walkGrid(const Mesh& mesh, const std::vector<int>& elements, std::vector<int>& cellAt,
              std::vector<char>& followed, DisplayGrid& grid) {
    bool ok = elements.size() > 1;
    std::vector<int> touched, marked;
    for (int e : elements) {
        const Element& el = mesh.elements[size_t(e)];
        if (el.level != 0 || el.cornerCount != 4) ok = false;
        if (!ok) break;
        for (int c : el.corners)
            if (c < 0 || size_t(c) >= mesh.vertices.size()) ok = false;
        if (!ok) break;
        int& at = cellAt[size_t(el.corners[0])];
        if (at >= 0) ok = false; // two cells on one grid point: no grid
        at = e;
        touched.push_back(el.corners[0]);
    }
    auto next = [&](int e, int corner) {
        return cellAt[size_t(mesh.elements[size_t(e)].corners[size_t(corner)])];
    };
    int origin = -1;
    if (ok) {
        for (int e : elements)
            for (int corner : {1, 3}) {
                const int v = mesh.elements[size_t(e)].corners[size_t(corner)];
                if (!followed[size_t(v)]) followed[size_t(v)] = 1, marked.push_back(v);
            }
        for (int e : elements)
            if (!followed[size_t(mesh.elements[size_t(e)].corners[0])]) {
                if (origin >= 0) ok = false; // two corners (0, 0): no grid
                origin = e;
            }
        ok = ok && origin >= 0;
    }
    if (ok) {
        // Along j from (0, 0), then along i from each cell of that first column.
        std::vector<int> column{origin};
        while (column.size() <= elements.size() && next(column.back(), 3) >= 0)
            column.push_back(next(column.back(), 3));
        const size_t nv = column.size(), nu = elements.size() / nv;
        ok = nu * nv == elements.size() && nu * nv > 1;
        std::vector<int> cells(elements.size(), -1);
        for (size_t j = 0; ok && j < nv; ++j) {
            int e = column[j];
            for (size_t i = 0; ok && i < nu; ++i) {
                if (e < 0) {
                    ok = false;
                    break;
                }
                cells[i * nv + j] = e;
                e = next(e, 1);
            }
            ok = ok && e < 0; // the row ends at the grid's edge
        }
        // Every cell meets its neighbours on the shared grid points.
        auto corner = [&](size_t i, size_t j, int k) {
            return mesh.elements[size_t(cells[i * nv + j])].corners[size_t(k)];
        };
        grid.points.assign((nu + 1) * (nv + 1), -1);
        for (size_t i = 0; ok && i < nu; ++i)
            for (size_t j = 0; ok && j < nv; ++j) {
                const std::pair<size_t, size_t> at[4] = {
                    {i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
                for (int k = 0; k < 4; ++k) {
                    int& p = grid.points[at[k].first * (nv + 1) + at[k].second];
                    if (p >= 0 && p != corner(i, j, k)) ok = false;
                    p = corner(i, j, k);
                }
            }
        if (ok) grid.nu = int(nu), grid.nv = int(nv), grid.cells = std::move(cells);
    }
    for (int v : touched) cellAt[size_t(v)] = -1;
    for (int v : marked) followed[size_t(v)] = 0;
    return ok;
}

} // namespace

std::vector<DisplayGrid> displayGrids(const Mesh& mesh) {
    // The elements of each scene polygon, polygons in the order of their first element.
    std::map<std::pair<int, int>, size_t> polygonIndex;
    std::vector<std::vector<int>> polygons;
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Element& el = mesh.elements[e];
        if (el.polygon < 0) continue;
        auto [it, added] = polygonIndex.try_emplace({el.surface, el.polygon}, polygons.size());
        if (added) polygons.emplace_back();
        polygons[it->second].push_back(int(e));
    }
    std::vector<DisplayGrid> grids;
    std::vector<int> cellAt(mesh.vertices.size(), -1);
    std::vector<char> followed(mesh.vertices.size(), 0);
    for (const std::vector<int>& elements : polygons) {
        DisplayGrid g;
        if (walkGrid(mesh, elements, cellAt, followed, g)) grids.push_back(std::move(g));
    }
    return grids;
}

} // namespace rad
