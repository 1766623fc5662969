#include "core/formfactors/hemicube.h"

#include "core/base/check.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/lambert.h"

#include <algorithm>
#include <cmath>

namespace rad {

double cellCentreDelta(const vec3& d, double dA) {
    double r2 = glm::dot(d, d);
    return d.z * dA / (pi * r2 * r2);
}

void Hemicube::init() {
    const int R = resolution;
    RAD_CHECK(R >= 2 && R % 2 == 0, "the hemicube resolution is even and at least 2");
    const int h = R / 2;
    // The five faces: eye frame, extent on the plane at distance 1, place in the cross image.
    faces[size_t(HemicubeFace::top)] = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, -1, 1, -1, 1, h, h, R, R};
    faces[size_t(HemicubeFace::posU)] = {{0, 0, -1}, {0, -1, 0}, {1, 0, 0}, -1, 0, -1,
                                         1,          3 * h,      h,         h,  R};
    faces[size_t(HemicubeFace::negU)] = {{0, 0, 1}, {0, -1, 0}, {-1, 0, 0}, 0, 1, -1,
                                         1,         0,          h,          h, R};
    faces[size_t(HemicubeFace::posV)] = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, -1, 1, 0, 1, h, 0, R, h};
    faces[size_t(HemicubeFace::negV)] = {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}, -1, 1, -1,
                                         0,         h,          3 * h,      R,  h};

    // The delta form factor of every cell of every face.
    const int n = imageSize();
    const double s = 2.0 / R, dA = s * s;
    delta.assign(size_t(n) * size_t(n), 0.0);
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const HemicubeFaceFrame& F = faces[size_t(f)];
        for (int j = 0; j < F.height; ++j)
            for (int i = 0; i < F.width; ++i) {
                double value = 0;
                if (rule == DeltaRule::cellCentre) {
                    value = cellCentreDelta(cellDirection(HemicubeFace(f), i + 0.5, j + 0.5), dA);
                } else if (f == int(HemicubeFace::top)) {
                    // B-3 superposition on the cell's rectangle [x0,x1] x [y0,y1] at height 1.
                    vec3 a = cellDirection(HemicubeFace::top, i, j),
                         b = cellDirection(HemicubeFace::top, i + 1, j + 1);
                    value = pointToParallelRectangle(std::min(a.x, b.x), std::max(a.x, b.x),
                                                     std::min(a.y, b.y), std::max(a.y, b.y), 1.0);
                } else {
                    // Lambert's formula on the cell's rectangle, its front towards the centre.
                    std::vector<point3> cellPolygon = {cellDirection(HemicubeFace(f), i, j),
                                                       cellDirection(HemicubeFace(f), i + 1, j),
                                                       cellDirection(HemicubeFace(f), i + 1, j + 1),
                                                       cellDirection(HemicubeFace(f), i, j + 1)};
                    value = pointToPolygon({0, 0, 0}, {0, 0, 1}, cellPolygon);
                }
                delta[cellIndex(HemicubeFace(f), i, j)] = value;
            }
    }
}

size_t Hemicube::cellIndex(HemicubeFace f, int i, int j) const {
    const HemicubeFaceFrame& F = faces[size_t(f)];
    RAD_CHECK(i >= 0 && i < F.width && j >= 0 && j < F.height, "a cell of the face");
    return size_t(F.y0 + j) * size_t(imageSize()) + size_t(F.x0 + i);
}

vec3 Hemicube::cellDirection(HemicubeFace f, double i, double j) const {
    const HemicubeFaceFrame& F = faces[size_t(f)];
    double ex = F.left + i * (F.rightEdge - F.left) / F.width;
    double ey = F.bottom + j * (F.topEdge - F.bottom) / F.height;
    return F.forward + ex * F.right + ey * F.up;
}

void Hemicube::cellOf(const vec3& d, HemicubeFace& f, int& i, int& j) const {
    // The face the direction leaves the cube through: its largest component (z only above).
    double ax = std::abs(d.x), ay = std::abs(d.y);
    if (d.z >= ax && d.z >= ay)
        f = HemicubeFace::top;
    else if (ax >= ay)
        f = d.x > 0 ? HemicubeFace::posU : HemicubeFace::negU;
    else
        f = d.y > 0 ? HemicubeFace::posV : HemicubeFace::negV;
    const HemicubeFaceFrame& F = faces[size_t(f)];
    double ez = glm::dot(d, F.forward);
    double ex = glm::dot(d, F.right) / ez, ey = glm::dot(d, F.up) / ez;
    i = std::clamp(int(std::floor((ex - F.left) / (F.rightEdge - F.left) * F.width)), 0,
                   F.width - 1);
    j = std::clamp(int(std::floor((ey - F.bottom) / (F.topEdge - F.bottom) * F.height)), 0,
                   F.height - 1);
}

double Hemicube::faceSum(HemicubeFace f) const {
    const HemicubeFaceFrame& F = faces[size_t(f)];
    double sum = 0;
    for (int j = 0; j < F.height; ++j)
        for (int i = 0; i < F.width; ++i) sum += cellDelta(f, i, j);
    return sum;
}

double Hemicube::totalSum() const {
    double sum = 0;
    for (int f = 0; f < hemicubeFaceCount; ++f) sum += faceSum(HemicubeFace(f));
    return sum;
}

void Hemicube::addRow(const uint32_t* items, double weight, std::vector<double>& row) const {
    // Sum the delta form factors of every cell that sees element k (id k + 1).
    const size_t cells = delta.size(), n = row.size();
    for (size_t c = 0; c < cells; ++c) {
        uint32_t id = items[c];
        if (id != 0 && id <= n) row[id - 1] += weight * delta[c];
    }
}

glm::dmat4 worldFromHemicube(const TangentFrame& t) {
    return glm::dmat4(glm::dvec4(t.u, 0), glm::dvec4(t.v, 0), glm::dvec4(t.n, 0),
                      glm::dvec4(t.origin, 1));
}

glm::dmat4 hemicubeFromWorld(const TangentFrame& t) {
    // The inverse of a rotation and a translation: the transposed rotation, then -R^T origin.
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = t.u[c];
        m[c][1] = t.v[c];
        m[c][2] = t.n[c];
    }
    m[3] =
        glm::dvec4(-glm::dot(t.u, t.origin), -glm::dot(t.v, t.origin), -glm::dot(t.n, t.origin), 1);
    return m;
}

glm::dmat4 eyeFromHemicube(const HemicubeFaceFrame& f) {
    // Rows: right, up, -forward (the eye looks down its -z axis).
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = f.right[c];
        m[c][1] = f.up[c];
        m[c][2] = -f.forward[c];
    }
    return m;
}

glm::dmat4 clipFromEye(const HemicubeFaceFrame& f, double zn, double zf) {
    // glFrustum with the face's extent on the plane at distance 1, scaled to the near plane.
    double l = f.left * zn, r = f.rightEdge * zn, b = f.bottom * zn, t = f.topEdge * zn;
    glm::dmat4 m(0.0);
    m[0][0] = 2 * zn / (r - l);
    m[1][1] = 2 * zn / (t - b);
    m[2][0] = (r + l) / (r - l);
    m[2][1] = (t + b) / (t - b);
    m[2][2] = -(zf + zn) / (zf - zn);
    m[2][3] = -1;
    m[3][2] = -2 * zf * zn / (zf - zn);
    return m;
}

uint32_t hemicubeOutcode(const vec3& p, const Hemicube& cube) {
    uint32_t code = 0;
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const HemicubeFaceFrame& F = cube.faces[size_t(f)];
        double ez = glm::dot(p, F.forward), ex = glm::dot(p, F.right), ey = glm::dot(p, F.up);
        // The four side planes of the face's pyramid: left <= ex/ez <= right, bottom <= ey/ez <=
        // top.
        if (ex < F.left * ez) code |= 1u << (4 * f);
        if (ex > F.rightEdge * ez) code |= 2u << (4 * f);
        if (ey < F.bottom * ez) code |= 4u << (4 * f);
        if (ey > F.topEdge * ez) code |= 8u << (4 * f);
    }
    // On or below the horizon: no face sees it (the four planes alone leave the cone below).
    if (p.z <= 0) code |= horizonBit;
    return code;
}

unsigned facesFromOutcode(uint32_t andCode) {
    if (andCode & horizonBit) return 0;
    unsigned mask = 0;
    for (int f = 0; f < hemicubeFaceCount; ++f)
        if (((andCode >> (4 * f)) & 0xFu) == 0) mask |= 1u << f;
    return mask;
}

unsigned facesThatMaySee(const vec3* points, int count, const Hemicube& cube) {
    uint32_t all = ~0u;
    for (int k = 0; k < count; ++k) all &= hemicubeOutcode(points[k], cube);
    return facesFromOutcode(all);
}

} // namespace rad
