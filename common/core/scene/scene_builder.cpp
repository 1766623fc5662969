#include "core/scene/scene_builder.h"

#include <algorithm>

namespace rad {

Loop PlaneGrid::rect(double u0, double u1, double v0, double v1) const {
    return facing({at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)}, front);
}

Loop facing(Loop loop, const vec3& front) {
    Loop out;
    for (auto& p : loop)
        if (out.empty() || glm::length(p - out.back()) > 1e-12) out.push_back(p);
    while (out.size() > 1 && glm::length(out.front() - out.back()) <= 1e-12) out.pop_back();
    if (glm::dot(newellNormal(out), front) < 0) std::reverse(out.begin(), out.end());
    return out;
}

std::vector<Loop> wallCells(const PlaneGrid& g, const std::vector<double>& uBreaks,
                            const std::vector<double>& vBreaks,
                            const std::vector<Opening>& openings) {
    std::vector<Loop> cells;
    for (size_t i = 0; i + 1 < uBreaks.size(); ++i)
        for (size_t j = 0; j + 1 < vBreaks.size(); ++j) {
            double u0 = uBreaks[i], u1 = uBreaks[i + 1], v0 = vBreaks[j], v1 = vBreaks[j + 1];
            if (!(u1 > u0 && v1 > v0)) continue;
            double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
            bool open = std::any_of(openings.begin(), openings.end(),
                                    [&](const Opening& o) { return o.contains(uc, vc); });
            if (!open) cells.push_back(g.rect(u0, u1, v0, v1));
        }
    return cells;
}

std::vector<Loop> boxFaces(const point3& lo, const point3& hi, const BoxFaces& which) {
    std::vector<Loop> faces;
    auto face = [&](bool wanted, Loop loop, vec3 out) {
        if (wanted) faces.push_back(facing(std::move(loop), out));
    };
    const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
    face(which.bottom, {{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}, {0, -1, 0});
    face(which.top, {{x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}}, {0, 1, 0});
    face(which.xLo, {{x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}}, {-1, 0, 0});
    face(which.xHi, {{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}}, {1, 0, 0});
    face(which.zLo, {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}}, {0, 0, -1});
    face(which.zHi, {{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}, {0, 0, 1});
    return faces;
}

void SceneParts::add(const std::string& name, int material, const std::vector<Loop>& loops) {
    for (auto& p : parts)
        if (p.name == name && p.material == material) {
            p.loops.insert(p.loops.end(), loops.begin(), loops.end());
            return;
        }
    parts.push_back({name, material, loops});
}

void SceneParts::addTo(Scene& scene) const {
    for (auto& p : parts) scene.addSurface(p.name, p.material, p.loops);
}

} // namespace rad
