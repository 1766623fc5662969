#include "core/display/display_lod.h"

#include "core/display/display_grids.h"
#include "core/geometry/weld_key.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace rad {

namespace {

// The eye as a homogeneous point: the one point that clip space sends to x = y = w = 0, i.e. the
// vector orthogonal to rows 0, 1 and 3 of the matrix (a 4D cross product, by cofactors).
glm::dvec4 eyeOf(const glm::dmat4& m) {
    auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::dvec4 a = row(0), b = row(1), c = row(3);
    auto det3 = [](glm::dvec3 u, glm::dvec3 v, glm::dvec3 w) {
        return glm::dot(u, glm::cross(v, w));
    };
    auto drop = [](const glm::dvec4& v, int k) { // v without its component k
        glm::dvec3 r;
        for (int i = 0, j = 0; i < 4; ++i)
            if (i != k) r[j++] = v[i];
        return r;
    };
    glm::dvec4 e;
    for (int k = 0; k < 4; ++k)
        e[k] = (k % 2 ? -1.0 : 1.0) * det3(drop(a, k), drop(b, k), drop(c, k));
    return e;
}

// Which sides of the clip volume a point is outside of, one bit a side.
inline int outcode(const glm::dvec4& c) {
    int m = 0;
    if (c.x < -c.w) m |= 1;
    if (c.x > c.w) m |= 2;
    if (c.y < -c.w) m |= 4;
    if (c.y > c.w) m |= 8;
    if (c.z < -c.w) m |= 16;
    if (c.z > c.w) m |= 32;
    return m;
}

} // namespace

namespace {

// Who meets each vertex: users[v], the elements with that corner; placeUsers[vertexPlace[v]],
// how many planes have a vertex at v's place (rounded as the mesher rounds them).
struct VertexSharing {
    std::vector<int> users, vertexPlace, placeUsers;
};

VertexSharing vertexSharing(const Mesh& mesh) {
    VertexSharing s;
    s.users.assign(mesh.vertices.size(), 0);
    for (const Element& e : mesh.elements)
        for (int k = 0; k < e.cornerCount; ++k) {
            const int v = e.corners[size_t(k)];
            if (v >= 0 && size_t(v) < s.users.size()) ++s.users[size_t(v)];
        }
    Bounds box;
    for (const point3& v : mesh.vertices) box.add(v);
    const double quantum = weldQuantum(box.diagonal());
    std::map<WeldKey, int> placeIndex;
    std::vector<int> vertexPlane(mesh.vertices.size(), -1);
    s.vertexPlace.assign(mesh.vertices.size(), -1);
    for (const Element& e : mesh.elements)
        for (int k = 0; k < e.cornerCount; ++k) {
            const int v = e.corners[size_t(k)];
            if (v < 0 || size_t(v) >= mesh.vertices.size() || vertexPlane[size_t(v)] >= 0) continue;
            vertexPlane[size_t(v)] = e.plane;
            const point3& q = mesh.vertices[size_t(v)];
            auto [it, added] =
                placeIndex.try_emplace(weldKey(q, quantum), int(s.placeUsers.size()));
            if (added) s.placeUsers.push_back(0);
            ++s.placeUsers[size_t(it->second)]; // one vertex of one plane (vertices are per plane)
            s.vertexPlace[size_t(v)] = it->second;
        }
    return s;
}

// Whether a display grid is still the uniform mesh's cells (each cell one unrefined quad on the
// grid's points, no element in two grids); if so its cells are marked in `claimed`.
bool claimCells(const Mesh& mesh, const DisplayGrid& mg, std::vector<char>& claimed) {
    const size_t elementCount = mesh.elements.size();
    const size_t nu = size_t(std::max(mg.nu, 0)), nv = size_t(std::max(mg.nv, 0));
    bool ok =
        nu > 0 && nv > 0 && mg.cells.size() == nu * nv && mg.points.size() == (nu + 1) * (nv + 1);
    std::vector<int> mine;
    for (size_t i = 0; ok && i < nu; ++i)
        for (size_t j = 0; ok && j < nv; ++j) {
            const int e = mg.cells[i * nv + j];
            if (e < 0 || size_t(e) >= elementCount || claimed[size_t(e)]) {
                ok = false;
                break;
            }
            const Element& el = mesh.elements[size_t(e)];
            auto point = [&](size_t a, size_t c) { return mg.points[a * (nv + 1) + c]; };
            ok = el.level == 0 && el.cornerCount == 4 && el.corners[0] == point(i, j) &&
                 el.corners[1] == point(i + 1, j) && el.corners[2] == point(i + 1, j + 1) &&
                 el.corners[3] == point(i, j + 1);
            if (ok) claimed[size_t(e)] = 1, mine.push_back(e);
        }
    for (int p : mg.points) ok = ok && p >= 0 && size_t(p) < mesh.vertices.size();
    if (!ok)
        for (int e : mine) claimed[size_t(e)] = 0;
    return ok;
}

// The shortest side of a grid's cells; at(i, j) is point (i, j).
template <class At> double shortestCellSide(int nu, int nv, At&& at) {
    double shortest = 1e300;
    for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
            if (i < nu) shortest = std::min(shortest, glm::length(at(i + 1, j) - at(i, j)));
            if (j < nv) shortest = std::min(shortest, glm::length(at(i, j + 1) - at(i, j)));
        }
    return shortest;
}

// Border points where another element meets the grid: one of its plane using the same vertex, or
// one of another plane (across a crease) with a vertex at the same place. Those stay on every
// merged block's outline, so both sides keep meeting vertex to vertex.
std::vector<char> sharedBorderPoints(const std::vector<int>& points, int nu, int nv,
                                     const VertexSharing& sharing) {
    std::vector<char> shared(points.size(), 0);
    for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
            if (i != 0 && i != nu && j != 0 && j != nv) continue;
            const int inside = (i > 0 && j > 0) + (i < nu && j > 0) + (i > 0 && j < nv) +
                               (i < nu && j < nv); // cells of the grid around it
            const size_t p = size_t(i) * size_t(nv + 1) + size_t(j);
            const int v = points[p];
            shared[p] = sharing.users[size_t(v)] > inside ||
                        sharing.placeUsers[size_t(sharing.vertexPlace[size_t(v)])] > 1;
        }
    return shared;
}

// Kept (shared) points along each border line, as prefix counts (bottom, top, left, right).
std::array<std::vector<int>, 4> keptPrefixes(const std::vector<char>& shared, int nu, int nv) {
    std::array<std::vector<int>, 4> out;
    for (int line = 0; line < 4; ++line) {
        const bool alongI = line < 2;
        const int n = alongI ? nu : nv, fixed = line == 1 ? nv : line == 3 ? nu : 0;
        auto& prefix = out[size_t(line)];
        prefix.assign(size_t(n) + 2, 0);
        for (int x = 0; x <= n; ++x) {
            const size_t p = alongI ? size_t(x) * size_t(nv + 1) + size_t(fixed)
                                    : size_t(fixed) * size_t(nv + 1) + size_t(x);
            prefix[size_t(x) + 1] = prefix[size_t(x)] + shared[p];
        }
    }
    return out;
}

} // namespace

DisplayLod::DisplayLod(const Mesh& mesh) : vertices_(mesh.vertices) {
    const size_t elementCount = mesh.elements.size();
    std::vector<char> claimed(elementCount, 0);
    const VertexSharing sharing = vertexSharing(mesh);
    for (const DisplayGrid& mg : displayGrids(mesh)) {
        if (!claimCells(mesh, mg, claimed)) continue;
        const size_t nv = size_t(mg.nv);
        Grid g;
        g.nu = mg.nu, g.nv = mg.nv;
        g.points = mg.points, g.cells = mg.cells;
        g.first = int(order_.size());
        g.normal = mesh.elements[size_t(g.cells[0])].normal;
        order_.insert(order_.end(), g.cells.begin(), g.cells.end()); // row by row
        auto at = [&](int i, int j) {
            return mesh.vertices[size_t(g.points[size_t(i) * (nv + 1) + size_t(j)])];
        };
        g.corners = {at(0, 0), at(g.nu, 0), at(g.nu, g.nv), at(0, g.nv)};
        g.shortestSide = shortestCellSide(g.nu, g.nv, at);
        g.sharedPoint = sharedBorderPoints(g.points, g.nu, g.nv, sharing);
        g.keptPrefix = keptPrefixes(g.sharedPoint, g.nu, g.nv);
        grids_.push_back(std::move(g));
    }
    restBegin_ = int(order_.size());
    for (size_t e = 0; e < elementCount; ++e)
        if (!claimed[e]) order_.push_back(int(e));
    elementArea_.resize(elementCount);
    for (size_t e = 0; e < elementCount; ++e) elementArea_[e] = mesh.elements[e].area;
}

void DisplayLod::setElementValues(const std::vector<Rgb>& values) {
    if (values.size() != elementArea_.size())
        throw std::invalid_argument("display level of detail: " + std::to_string(values.size()) +
                                    " element values for " + std::to_string(elementArea_.size()) +
                                    " elements");
    // Per grid, a summed-area table: sums[(i, j)] holds (sum of value * area, sum of area) over
    // the cells [0, i) x [0, j), so any block's mean costs four look-ups.
    for (Grid& g : grids_) {
        const size_t stride = size_t(g.nv + 1);
        g.sums.assign(size_t(g.nu + 1) * stride * 4, 0.0);
        for (int i = 0; i < g.nu; ++i)
            for (int j = 0; j < g.nv; ++j) {
                const int e = g.cells[size_t(i) * size_t(g.nv) + size_t(j)];
                const double a = elementArea_[size_t(e)];
                const Rgb& v = values[size_t(e)];
                const double cell[4] = {v.r * a, v.g * a, v.b * a, a};
                double* s = &g.sums[((size_t(i) + 1) * stride + size_t(j) + 1) * 4];
                const double* left = &g.sums[(size_t(i) * stride + size_t(j) + 1) * 4];
                const double* below = &g.sums[((size_t(i) + 1) * stride + size_t(j)) * 4];
                const double* corner = &g.sums[(size_t(i) * stride + size_t(j)) * 4];
                for (int k = 0; k < 4; ++k) s[k] = cell[k] + left[k] + below[k] - corner[k];
            }
    }
    haveElementValues_ = true;
}

void DisplayLod::setVertexValues(const std::vector<Rgb>& values) {
    if (values.size() != vertices_.size())
        throw std::invalid_argument("display level of detail: " + std::to_string(values.size()) +
                                    " vertex values for " + std::to_string(vertices_.size()) +
                                    " vertices");
    vertexValues_ = values;
}

// One select() call: the view's numbers, and the grid being walked.
struct LodBlock {
    int i0, j0, i1, j1; // cells [i0, i1) x [j0, j1)
};

// Per-grid working arrays, kept from call to call (they grow to the largest grid once).
struct LodScratch {
    // The current grid's points: outside which sides of the view (outcode), where on the
    // screen (pixels), whether behind the eye; where short two-cell sides start (prefix counts).
    std::vector<int> codeAt, mergeable;
    std::vector<float> screenX, screenY;
    std::vector<char> behind;
    std::vector<std::pair<int, int>> outline;    // a merged block's outline
    std::vector<LodBlock> blocks;                // the current grid's merged blocks
    std::vector<int> drawnBy;                    // per cell: its block, -2 as it is, -1 not drawn
    std::vector<int> side;                       // grid positions along one side of a block
    std::vector<std::pair<double, int>> visible; // grids in view, by depth
};

struct DisplayLod::Walk {
    Walk(const DisplayLod& l, const LodOptions& o, Frame& f, const LodView& view, LodScratch& s)
        : lod(l), options(o), frame(f), clip(view.clipFromWorld), halfWidth(view.width / 2),
          halfHeight(view.height / 2), codeAt(s.codeAt), mergeable(s.mergeable), screenX(s.screenX),
          screenY(s.screenY), behind(s.behind), outline(s.outline), blocks(s.blocks),
          drawnBy(s.drawnBy), side(s.side) {}
    const DisplayLod& lod;
    const LodOptions& options;
    Frame& frame;
    glm::dmat4 clip;
    double halfWidth = 1, halfHeight = 1; // NDC to pixels
    const Grid* g = nullptr;
    std::vector<int>&codeAt, &mergeable;
    std::vector<float>&screenX, &screenY;
    std::vector<char>& behind;
    std::vector<std::pair<int, int>>& outline;
    using Block = LodBlock;
    std::vector<Block>& blocks;
    std::vector<int>& drawnBy;
    std::vector<int>& side;

    size_t pointIndex(int i, int j) const { return size_t(i) * size_t(g->nv + 1) + size_t(j); }
    point3 at(int i, int j) const { return lod.vertices_[size_t(g->points[pointIndex(i, j)])]; }
    int cellIndex(int i, int j) const { return i * g->nv + j; }
    // Pixels between two grid points on the screen (infinite if either is behind the eye).
    double pixels(int ia, int ja, int ib, int jb) const {
        const size_t a = pointIndex(ia, ja), b = pointIndex(ib, jb);
        if (behind[a] | behind[b]) return 1e300;
        const float dx = screenX[b] - screenX[a], dy = screenY[b] - screenY[a];
        return std::sqrt(dx * dx + dy * dy);
    }
    bool within(size_t a, size_t b, float limit2) const { // at most sqrt(limit2) pixels apart
        const float dx = screenX[b] - screenX[a], dy = screenY[b] - screenY[a];
        return !(behind[a] | behind[b]) && dx * dx + dy * dy <= limit2;
    }
    void fine(int begin, int end) {
        frame.fineElements += end - begin;
        if (!frame.fine.empty() && frame.fine.back().end == begin)
            frame.fine.back().end = end;
        else
            frame.fine.push_back({begin, end});
    }
    void mark(const Block& b, int value) {
        for (int i = b.i0; i < b.i1; ++i)
            std::fill_n(&drawnBy[size_t(cellIndex(i, b.j0))], b.j1 - b.j0, value);
    }

    // Projects the grid's points. Returns false when no block of two cells can be small enough
    // (no two-cell side spans `pixels` or less): the grid is then drawn as it is.
    bool project() {
        const int nu = g->nu, nv = g->nv;
        const size_t count = size_t(nu + 1) * size_t(nv + 1);
        codeAt.resize(count), screenX.resize(count), screenY.resize(count), behind.resize(count);
        for (size_t p = 0; p < count; ++p) {
            const glm::dvec4 c = clip * glm::dvec4(lod.vertices_[size_t(g->points[p])], 1.0);
            codeAt[p] = outcode(c);
            behind[p] = !(c.w > 0);
            const double inv = behind[p] ? 0.0 : 1.0 / c.w;
            screenX[p] = float(c.x * inv * halfWidth), screenY[p] = float(c.y * inv * halfHeight);
        }
        // mergeable: a count, over the points (0..i) x (0..j), of those where a side two cells
        // long (along i or j) spans `pixels` or less; a block without any stays as it is.
        const size_t stride = size_t(nv + 2), row = size_t(nv + 1);
        const float limit2 = float(options.pixels * options.pixels);
        mergeable.assign(size_t(nu + 2) * stride, 0);
        bool any = false;
        for (int i = 0; i <= nu; ++i)
            for (int j = 0; j <= nv; ++j) {
                const size_t p = pointIndex(i, j);
                const bool here = (i + 2 <= nu && within(p, p + 2 * row, limit2)) ||
                                  (j + 2 <= nv && within(p, p + 2, limit2));
                any = any || here;
                mergeable[size_t(i + 1) * stride + size_t(j + 1)] =
                    int(here) + mergeable[size_t(i) * stride + size_t(j + 1)] +
                    mergeable[size_t(i + 1) * stride + size_t(j)] -
                    mergeable[size_t(i) * stride + size_t(j)];
            }
        return any;
    }
    // The points a block's outline must keep where it lies on the grid's border (corners left
    // out).
    int keptOnBorder(int i0, int j0, int i1, int j1) const {
        auto inner = [&](int line, int lo, int hi) {
            const auto& p = g->keptPrefix[size_t(line)];
            return p[size_t(hi)] - p[size_t(lo) + 1];
        };
        return (j0 == 0 ? inner(0, i0, i1) : 0) + (j1 == g->nv ? inner(1, i0, i1) : 0) +
               (i0 == 0 ? inner(2, j0, j1) : 0) + (i1 == g->nu ? inner(3, j0, j1) : 0);
    }
    // Whether any point of [i0, i1] x [j0, j1] starts a short two-cell side.
    bool canMerge(int i0, int j0, int i1, int j1) const {
        const size_t stride = size_t(g->nv + 2);
        auto M = [&](int i, int j) { return mergeable[size_t(i) * stride + size_t(j)]; };
        return M(i1 + 1, j1 + 1) - M(i0, j1 + 1) - M(i1 + 1, j0) + M(i0, j0) > 0;
    }

    // The block of cells [i0, i1) x [j0, j1): merged, left out, or halved where it is too long.
    void visit(int i0, int j0, int i1, int j1) {
        const int code = codeAt[pointIndex(i0, j0)] & codeAt[pointIndex(i1, j0)] &
                         codeAt[pointIndex(i1, j1)] & codeAt[pointIndex(i0, j1)];
        if (code) { // wholly outside one side of the view
            frame.culledElements += (i1 - i0) * (j1 - j0);
            return;
        }
        if (!canMerge(i0, j0, i1, j1)) { // every cell as it is, row by row
            for (int i = i0; i < i1; ++i)
                fine(g->first + cellIndex(i, j0), g->first + cellIndex(i, j1));
            mark({i0, j0, i1, j1}, -2);
            return;
        }
        // Its extent on the screen along i and along j: its sides are straight lines there too.
        const double alongI = std::max(pixels(i0, j0, i1, j0), pixels(i0, j1, i1, j1));
        const double alongJ = std::max(pixels(i0, j0, i0, j1), pixels(i1, j0, i1, j1));
        const bool splitI = alongI > options.pixels && i1 - i0 > 1;
        const bool splitJ = alongJ > options.pixels && j1 - j0 > 1;
        if (!splitI && !splitJ) {
            if (i1 - i0 == 1 && j1 - j0 == 1) { // one cell: itself
                drawnBy[size_t(cellIndex(i0, j0))] = -2;
                fine(g->first + cellIndex(i0, j0), g->first + cellIndex(i0, j0) + 1);
            } else if (2 + keptOnBorder(i0, j0, i1, j1) >= 2 * (i1 - i0) * (j1 - j0)) {
                // Its outline would keep so many border points that its polygon would need as
                // many triangles as its cells: draw the cells.
                for (int i = i0; i < i1; ++i)
                    fine(g->first + cellIndex(i, j0), g->first + cellIndex(i, j1));
                mark({i0, j0, i1, j1}, -2);
            } else { // small enough each way, or one cell wide that way: one polygon
                blocks.push_back({i0, j0, i1, j1});
                mark(blocks.back(), int(blocks.size()) - 1);
                frame.mergedElements += (i1 - i0) * (j1 - j0);
                ++frame.coarseBlocks;
            }
            return;
        }
        const int im = splitI ? i0 + (i1 - i0 + 1) / 2 : i1;
        const int jm = splitJ ? j0 + (j1 - j0 + 1) / 2 : j1;
        visit(i0, j0, im, jm);
        if (splitJ) visit(i0, jm, im, j1);
        if (splitI) visit(im, j0, i1, jm);
        if (splitI && splitJ) visit(im, jm, i1, j1);
    }

    // The positions along one side of a block where the drawn neighbours across it have corners:
    // `alongI` says which way the side runs, from lo to hi; `across` is the neighbours' row or
    // column (outside the grid: every point is kept, so the next polygon meets it vertex to
    // vertex).
    void sideOf(bool alongI, int lo, int hi, int across) {
        side.assign({lo, hi});
        const int acrossCount = alongI ? g->nv : g->nu;
        if (across < 0 || across >= acrossCount) {
            // The grid's own border: keep the points another element of the plane shares (there
            // the next polygon meets it vertex to vertex). A crease has no such point.
            const int line = across < 0 ? 0 : acrossCount;
            for (int x = lo + 1; x < hi; ++x)
                if (g->sharedPoint[alongI ? pointIndex(x, line) : pointIndex(line, x)])
                    side.push_back(x);
        } else {
            for (int x = lo; x < hi;) {
                const int by =
                    drawnBy[size_t(alongI ? cellIndex(x, across) : cellIndex(across, x))];
                int from = x, to = x + 1; // a cell drawn as it is
                if (by == -1) {           // not drawn (outside the view): nothing to meet
                    ++x;
                    continue;
                }
                if (by >= 0) {
                    const Block& b = blocks[size_t(by)];
                    from = alongI ? b.i0 : b.j0, to = alongI ? b.i1 : b.j1;
                }
                if (from > lo) side.push_back(from);
                if (to < hi) side.push_back(to);
                x = to;
            }
        }
        std::sort(side.begin(), side.end());
        side.erase(std::unique(side.begin(), side.end()), side.end());
    }
    // Emits one merged block: its outline through every neighbour corner, as triangles.
    void emit(const Block& bl) {
        outline.clear();  // grid points, counter-clockwise
        int sideStart[5]; // where each side starts in the outline
        sideStart[0] = 0;
        sideOf(true, bl.i0, bl.i1, bl.j0 - 1); // bottom, i rising
        for (size_t k = 0; k + 1 < side.size(); ++k) outline.push_back({side[k], bl.j0});
        sideStart[1] = int(outline.size());
        sideOf(false, bl.j0, bl.j1, bl.i1); // right, j rising
        for (size_t k = 0; k + 1 < side.size(); ++k) outline.push_back({bl.i1, side[k]});
        sideStart[2] = int(outline.size());
        sideOf(true, bl.i0, bl.i1, bl.j1); // top, i falling
        for (size_t k = side.size() - 1; k > 0; --k) outline.push_back({side[k], bl.j1});
        sideStart[3] = int(outline.size());
        sideOf(false, bl.j0, bl.j1, bl.i0 - 1); // left, j falling
        for (size_t k = side.size() - 1; k > 0; --k) outline.push_back({bl.i0, side[k]});
        sideStart[4] = int(outline.size());
        auto plain = [&](int k) { return sideStart[k + 1] - sideStart[k] == 1; }; // no T-vertex

        Rgb mean{0, 0, 0};
        if (options.flat && lod.haveElementValues_) {
            const size_t stride = size_t(g->nv + 1);
            auto S = [&](int i, int j, int k) {
                return g->sums[(size_t(i) * stride + size_t(j)) * 4 + size_t(k)];
            };
            auto box = [&](int k) {
                return S(bl.i1, bl.j1, k) - S(bl.i0, bl.j1, k) - S(bl.i1, bl.j0, k) +
                       S(bl.i0, bl.j0, k);
            };
            const double area = box(3);
            if (area > 0) mean = Rgb(box(0), box(1), box(2)) / area;
        }
        auto valueAt = [&](int i, int j) {
            if (options.flat) return mean;
            return lod.vertexValues_.empty()
                       ? Rgb(0.0)
                       : lod.vertexValues_[size_t(g->points[pointIndex(i, j)])];
        };
        auto push = [&](const point3& q, const Rgb& v) {
            frame.coarseVertices.insert(
                frame.coarseVertices.end(),
                {float(q.x), float(q.y), float(q.z), float(v.r), float(v.g), float(v.b)});
        };
        const auto base = std::uint32_t(frame.coarseVertices.size() / 6);
        const auto n = std::uint32_t(outline.size());
        auto outlineOf = [&](std::uint32_t first, std::uint32_t count) { // for the wireframe
            for (std::uint32_t k = 0; k < count; ++k)
                frame.coarseOutlines.insert(frame.coarseOutlines.end(),
                                            {first + k, first + (k + 1) % count});
        };
        // A fan from a corner whose two sides have no T-vertex covers every other side segment
        // with a triangle edge: n - 2 triangles. (Corner c starts side c and ends side c - 1.)
        for (int c = 0; c < 4; ++c)
            if (plain(c) && plain((c + 3) % 4)) {
                for (auto [i, j] : outline) push(at(i, j), valueAt(i, j));
                outlineOf(base, n);
                const auto apex = std::uint32_t(sideStart[c]);
                for (std::uint32_t k = 1; k + 1 < n; ++k)
                    frame.coarseTriangles.insert(
                        frame.coarseTriangles.end(),
                        {base + apex, base + (apex + k) % n, base + (apex + k + 1) % n});
                return;
            }
        // Otherwise a fan from the centre, n triangles.
        const point3 centre =
            0.25 * (at(bl.i0, bl.j0) + at(bl.i1, bl.j0) + at(bl.i1, bl.j1) + at(bl.i0, bl.j1));
        const Rgb centreValue = 0.25 * (valueAt(bl.i0, bl.j0) + valueAt(bl.i1, bl.j0) +
                                        valueAt(bl.i1, bl.j1) + valueAt(bl.i0, bl.j1));
        push(centre, centreValue);
        for (auto [i, j] : outline) push(at(i, j), valueAt(i, j));
        outlineOf(base + 1, n);
        for (std::uint32_t k = 0; k < n; ++k)
            frame.coarseTriangles.insert(frame.coarseTriangles.end(),
                                         {base, base + 1 + k, base + 1 + (k + 1) % n});
    }
};

void DisplayLod::select(const LodView& view, const LodOptions& options, Frame& frame) const {
    frame.fine.clear();
    frame.coarseVertices.clear();
    frame.coarseTriangles.clear();
    frame.coarseOutlines.clear();
    frame.fineElements = frame.mergedElements = frame.coarseBlocks = frame.culledElements = 0;

    thread_local LodScratch scratch; // select() may run on several threads, not re-entrantly
    Walk walk(*this, options, frame, view, scratch);
    const glm::dmat4& m = view.clipFromWorld;

    glm::dvec4 eye = eyeOf(m);
    const bool perspective = std::abs(eye.w) > 1e-12 * glm::length(glm::dvec3(eye));
    if (perspective) eye /= eye.w;

    // The grids in view, nearest first (by the nearest corner's depth).
    std::vector<std::pair<double, int>>& visible = scratch.visible;
    visible.clear();
    for (size_t k = 0; k < grids_.size(); ++k) {
        const Grid& g = grids_[k];
        const int count = g.nu * g.nv;
        if (options.cullBackFaces && perspective &&
            glm::dot(g.normal, glm::dvec3(eye) - g.corners[0]) <= 0) {
            frame.culledElements += count;
            continue;
        }
        walk.g = &g;
        const std::array<point3, 4>& p = g.corners;
        int code = ~0;
        double wMin = 1e300;
        for (const point3& q : p) {
            const glm::dvec4 c = m * glm::dvec4(q, 1.0);
            code &= outcode(c);
            wMin = std::min(wMin, c.w);
        }
        if (code) {
            frame.culledElements += count;
            continue;
        }
        visible.push_back({wMin, int(k)});
    }
    std::sort(visible.begin(), visible.end());

    // Pixels per scene unit at distance 1 (at least; rows 0 and 1 of the matrix carry the
    // projection's scale, NDC spans 2).
    const double perUnit =
        std::min(glm::length(glm::dvec3(m[0][0], m[1][0], m[2][0])) * view.width / 2,
                 glm::length(glm::dvec3(m[0][1], m[1][1], m[2][1])) * view.height / 2);
    for (auto [depth, k] : visible) {
        const Grid& g = grids_[size_t(k)];
        walk.g = &g;
        // Too near to merge anything? A short side s at distance D from the eye, in a plane at
        // distance h from it, spans at least about s * perUnit * h / D^2 pixels (h / D: the
        // foreshortening at the steepest). The farthest point of the grid is a corner.
        bool tooNear = false;
        if (perspective && options.pixels > 0) {
            const glm::dvec3 e(eye);
            const double h = std::abs(glm::dot(g.normal, e - g.corners[0]));
            double far2 = 0;
            for (const point3& q : g.corners) far2 = std::max(far2, glm::dot(q - e, q - e));
            // Two cells, with a margin of 1.5 for the small-side approximation.
            tooNear = 2 * g.shortestSide * perUnit * h / far2 > 1.5 * options.pixels;
        } else if (options.pixels <= 0) {
            tooNear = true;
        }
        if (tooNear || !walk.project()) { // nothing to merge: the whole grid as it is
            walk.fine(g.first, g.first + g.nu * g.nv);
            continue;
        }
        walk.blocks.clear();
        walk.drawnBy.assign(size_t(g.nu) * size_t(g.nv), -1);
        walk.visit(0, 0, g.nu, g.nv);
        for (const Walk::Block& b : walk.blocks) walk.emit(b);
    }
    if (restBegin_ < int(order_.size())) walk.fine(restBegin_, int(order_.size()));
}

} // namespace rad
