#include "core/scene/scene.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rad {

std::string located(const std::string& file, int line, const std::string& message) {
    std::ostringstream os;
    os << file;
    if (line > 0) os << ':' << line;
    os << ": " << message;
    return os.str();
}

double Surface::area() const {
    double a = 0;
    for (auto& p : polygons) a += p.area;
    return a;
}

Bounds Scene::bounds() const {
    Bounds b;
    for (auto& s : surfaces)
        for (auto& p : s.polygons)
            for (auto& v : p.vertices) b.add(v);
    return b;
}

size_t Scene::polygonCount() const {
    size_t n = 0;
    for (auto& s : surfaces) n += s.polygons.size();
    return n;
}

Rgb Scene::emittedPower() const {
    Rgb p{0, 0, 0};
    for (auto& s : surfaces) p += materialOf(s).emission * s.area();
    return p * metresPerUnit * metresPerUnit;
}

double Scene::totalArea() const {
    double a = 0;
    for (auto& s : surfaces) a += s.area();
    return a;
}

int Scene::addMaterial(const Material& m) {
    materials.push_back(m);
    return int(materials.size()) - 1;
}

const std::vector<vec3>& Surface::normalsOf(size_t p) const {
    static const std::vector<vec3> none;
    return p < normals.size() ? normals[p] : none;
}

int Scene::addSurface(const std::string& surfaceName, int material,
                      const std::vector<std::vector<point3>>& loops) {
    return addSurface(surfaceName, material, loops, {});
}

int Scene::addSurface(const std::string& surfaceName, int material,
                      const std::vector<std::vector<point3>>& loops,
                      const std::vector<std::vector<vec3>>& loopNormals) {
    Surface s{surfaceName, material, {}, {}};
    int dropped = 0;
    bool anyNormals = false;
    for (size_t li = 0; li < loops.size(); ++li) {
        const auto& loop = loops[li];
        if (loop.size() < 3) {
            ++dropped;
            continue;
        }
        Polygon whole{loop};
        whole.init();
        // A loop is degenerate when its area is negligible next to the square of its size.
        Bounds b;
        for (auto& v : loop) b.add(v);
        double size = b.diagonal();
        if (!(whole.area > 1e-12 * size * size)) {
            ++dropped;
            continue;
        }
        const std::vector<vec3>* given =
            li < loopNormals.size() && loopNormals[li].size() == loop.size() ? &loopNormals[li]
                                                                             : nullptr;
        for (auto& piece : convexPieces(loop, 1e-6 * size)) {
            // A piece's vertices are the loop's own: each takes the normal given at it.
            std::vector<vec3> normals;
            if (given)
                for (const point3& v : piece.vertices)
                    normals.push_back(
                        (*given)[size_t(std::find(loop.begin(), loop.end(), v) - loop.begin())]);
            anyNormals = anyNormals || given;
            s.polygons.push_back(piece);
            s.normals.push_back(std::move(normals));
        }
    }
    if (!anyNormals) s.normals.clear();
    if (!s.polygons.empty()) surfaces.push_back(std::move(s));
    return dropped;
}

void Scene::validate() const {
    for (auto& m : materials) {
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(m.rho[c]) || m.rho[c] < 0 || m.rho[c] >= 1) {
                std::ostringstream os;
                os << "material '" << m.name << "': reflectance " << m.rho[c]
                   << " is outside [0, 1) (rho >= 1 makes the radiosity system diverge)";
                throw InputError(os.str());
            }
            const Specular& sp = m.specular;
            if (!(sp.ks[c] >= 0 && sp.ks[c] <= 1 && sp.tf[c] >= 0 && sp.tf[c] <= 1 &&
                  m.rho[c] + (sp.kind == SpecularKind::glass ? 0 : sp.ks[c]) <= 1))
                throw InputError("material '" + m.name +
                                 "': Ks or Tf outside [0, 1], or Kd + Ks above 1");
            if (sp.kind == SpecularKind::glass && !(sp.ior >= 1 && sp.ior <= 10))
                throw InputError("material '" + m.name + "': glass needs Ni in [1, 10]");
            if (!(m.emission[c] >= 0 && m.emission[c] <= maxEmission)) {
                std::ostringstream os;
                os << "material '" << m.name << "': emission " << m.emission[c]
                   << " W/m^2 is outside [0, " << maxEmission << "]";
                throw InputError(os.str());
            }
        }
    }
    for (const Surface& s : surfaces)
        for (size_t p = 0; p < s.normals.size() && p < s.polygons.size(); ++p) {
            const std::vector<vec3>& n = s.normals[p];
            if (n.empty()) continue;
            if (n.size() != s.polygons[p].vertices.size())
                throw InputError("surface '" + s.name + "': polygon " + std::to_string(p) +
                                 " has " + std::to_string(n.size()) + " shading normals for " +
                                 std::to_string(s.polygons[p].vertices.size()) + " vertices");
            for (const vec3& v : n)
                if (!isFinite(v) || std::abs(glm::length(v) - 1) > 1e-6)
                    throw InputError("surface '" + s.name + "': a shading normal of polygon " +
                                     std::to_string(p) + " is not a finite unit vector");
        }
    if (surfaces.empty())
        throw InputError("scene '" + name + "' has no surface with a non-zero area");
}

Camera fitCamera(const Bounds& box, double fovYDegrees) {
    Camera c;
    c.fovYDegrees = fovYDegrees;
    c.target = box.centre();
    double radius = 0.5 * box.diagonal();
    double dist = radius / std::sin(0.5 * fovYDegrees * pi / 180.0);
    c.eye = c.target + vec3{0, 0, dist};
    c.up = {0, 1, 0};
    return c;
}

} // namespace rad
