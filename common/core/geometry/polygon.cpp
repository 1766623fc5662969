#include "core/geometry/polygon.h"

#include "core/base/check.h"

#include <cmath>

namespace rad {

vec3 newellNormal(const std::vector<point3>& v) {
    vec3 n{0, 0, 0};
    for (size_t i = 0; i < v.size(); ++i) {
        const point3& a = v[i];
        const point3& b = v[(i + 1) % v.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

void Polygon::init() {
    RAD_CHECK(vertices.size() >= 3, "a polygon has at least 3 vertices");
    vec3 n = newellNormal(vertices);
    double len = glm::length(n);
    area = 0.5 * len;
    normal = len > 0 ? n / len : vec3{0, 0, 0};
    // Area-weighted centroid of the fan triangles (exact for any planar simple polygon).
    point3 c{0, 0, 0};
    double w = 0;
    for (size_t i = 1; i + 1 < vertices.size(); ++i) {
        vec3 cr = glm::cross(vertices[i] - vertices[0], vertices[i + 1] - vertices[0]);
        double a = glm::dot(cr, normal) * 0.5; // signed, so concave fans still add up
        c += a * (vertices[0] + vertices[i] + vertices[i + 1]) / 3.0;
        w += a;
    }
    if (std::abs(w) > 0) {
        centroid = c / w;
    } else {
        centroid = point3{0, 0, 0};
        for (auto& p : vertices) centroid += p;
        centroid /= double(vertices.size());
    }
}

namespace {

// The sine of the angle at a between b and c, 0 where a side has no length.
double sineAt(const point3& a, const point3& b, const point3& c) {
    const double lengths = glm::length(b - a) * glm::length(c - a);
    return lengths > 0 ? glm::length(glm::cross(b - a, c - a)) / lengths : 0;
}

} // namespace

std::vector<std::array<point3, 3>> convexTriangles(const std::vector<point3>& v) {
    std::vector<std::array<point3, 3>> out;
    bool flat = false;
    for (size_t f = 1; f + 1 < v.size() && !flat; ++f)
        flat = !(sineAt(v[0], v[f], v[f + 1]) > 1e-9);
    if (!flat) {
        for (size_t f = 1; f + 1 < v.size(); ++f) out.push_back({v[0], v[f], v[f + 1]});
        return out;
    }
    point3 centre{0, 0, 0};
    for (const point3& p : v) centre += p;
    centre /= double(v.size()); // the vertex mean: inside a convex polygon
    for (size_t i = 0; i < v.size(); ++i) {
        const point3 &a = v[i], &b = v[(i + 1) % v.size()];
        if (a != b) out.push_back({centre, a, b});
    }
    return out;
}

double Polygon::planarityError() const {
    point3 mean{0, 0, 0};
    for (auto& p : vertices) mean += p;
    mean /= double(vertices.size());
    double err = 0;
    for (auto& p : vertices) err = std::max(err, std::abs(glm::dot(p - mean, normal)));
    return err;
}

bool Polygon::isConvex() const {
    // Convex: every vertex lies on the inner side of every edge. (Checking only that all
    // corners turn the same way would accept a pentagram, which winds twice.)
    const size_t n = vertices.size();
    for (size_t i = 0; i < n; ++i) {
        const point3& a = vertices[i];
        const point3& b = vertices[(i + 1) % n];
        vec3 edge = b - a;
        double len = glm::length(edge);
        if (len == 0) return false; // a repeated vertex
        for (size_t k = 0; k < n; ++k) {
            if (k == i || k == (i + 1) % n) continue;
            vec3 r = vertices[k] - a;
            if (glm::dot(glm::cross(edge, r), normal) < -1e-12 * len * glm::length(r)) return false;
        }
    }
    return true;
}

namespace {

// Is p inside (or on) triangle abc, all seen along the normal n?
bool insideTriangle(const point3& p, const point3& a, const point3& b, const point3& c,
                    const vec3& n) {
    return glm::dot(glm::cross(b - a, p - a), n) >= 0 &&
           glm::dot(glm::cross(c - b, p - b), n) >= 0 && glm::dot(glm::cross(a - c, p - c), n) >= 0;
}

} // namespace

std::vector<int> triangulate(const std::vector<point3>& v) {
    std::vector<int> out;
    vec3 n = newellNormal(v);
    std::vector<int> left(v.size());
    for (size_t i = 0; i < v.size(); ++i) left[i] = int(i);
    // Clip one ear at a time; a guard stops on polygons that are not simple.
    int guard = int(2 * v.size() * v.size()) + 8;
    while (left.size() > 3 && guard-- > 0) {
        bool clipped = false;
        for (size_t k = 0; k < left.size(); ++k) {
            int ia = left[(k + left.size() - 1) % left.size()], ib = left[k],
                ic = left[(k + 1) % left.size()];
            const point3 &a = v[ia], &b = v[ib], &c = v[ic];
            if (glm::dot(glm::cross(b - a, c - b), n) <= 0) continue; // reflex or flat corner
            bool empty = true;
            for (int j : left)
                if (j != ia && j != ib && j != ic && insideTriangle(v[j], a, b, c, n)) {
                    empty = false;
                    break;
                }
            if (!empty) continue;
            out.insert(out.end(), {ia, ib, ic});
            left.erase(left.begin() + long(k));
            clipped = true;
            break;
        }
        if (!clipped) break; // degenerate leftovers: fall back to a fan below
    }
    for (size_t k = 1; k + 1 < left.size(); ++k)
        out.insert(out.end(), {left[0], left[k], left[k + 1]});
    return out;
}

std::vector<Polygon> convexPieces(const std::vector<point3>& vertices, double tolerance) {
    Polygon whole{vertices};
    whole.init();
    if (vertices.size() == 3 || (whole.planarityError() <= tolerance && whole.isConvex()))
        return {whole};
    std::vector<Polygon> pieces;
    std::vector<int> tri = triangulate(vertices);
    for (size_t k = 0; k + 2 < tri.size(); k += 3) {
        Polygon t{{vertices[tri[k]], vertices[tri[k + 1]], vertices[tri[k + 2]]}};
        t.init();
        if (t.area > 0) pieces.push_back(t);
    }
    return pieces;
}

} // namespace rad
