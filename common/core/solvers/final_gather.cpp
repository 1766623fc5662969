#include "core/solvers/final_gather.h"

#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/base/stopwatch.h"
#include "core/geometry/ray_caster.h"
#include "core/mesh/adaptive.h"

#include <algorithm>
#include <cmath>

namespace rad {

namespace {

// A piece of an emitter: a quad (a, b, c, d), a triangle being the quad (a, b, c, c). The
// bilinear map of the unit square onto it, and its Jacobian (area per unit of s t).
struct LightPiece {
    point3 a, b, c, d;
    vec3 normal;
    Rgb emission;
    int samples = 1;                // k x k
    int surface = -1, polygon = -1; // where it came from (Scene::surfaces, its polygons)
    double area = 0;
    point3 at(double s, double t) const {
        return (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
    }
    double jacobian(double s, double t) const {
        const vec3 ds = (1 - t) * (b - a) + t * (c - d), dt = (1 - s) * (d - a) + s * (c - b);
        return glm::length(glm::cross(ds, dt));
    }
};

// The emitters, from the scene's polygons (exact geometry), split into quads and triangles, each
// with its share of `lightSamples` (k x k, by area).
std::vector<LightPiece> lightPieces(const Scene& scene, int lightSamples) {
    std::vector<LightPiece> lights;
    double lightArea = 0;
    for (size_t si = 0; si < scene.surfaces.size(); ++si) {
        const Surface& surface = scene.surfaces[si];
        const Rgb e = scene.materialOf(surface).emission;
        if (!(e.r > 0 || e.g > 0 || e.b > 0)) continue;
        for (size_t index = 0; index < surface.polygons.size(); ++index) {
            const Polygon& p = surface.polygons[index];
            const auto& v = p.vertices;
            const int sIndex = int(si), pIndex = int(index);
            if (v.size() == 4) {
                lights.push_back({v[0], v[1], v[2], v[3], p.normal, e, 1, sIndex, pIndex, 0});
            } else {
                for (const auto& t : convexTriangles(v)) // none flat: each has an area
                    lights.push_back({t[0], t[1], t[2], t[2], p.normal, e, 1, sIndex, pIndex, 0});
            }
            lightArea += p.area;
        }
    }
    for (LightPiece& l : lights) {
        const double area = l.c == l.d ? 0.5 * glm::length(glm::cross(l.b - l.a, l.c - l.a))
                                       : 0.5 * glm::length(glm::cross(l.c - l.a, l.d - l.b));
        l.area = area;
        const double share = lightArea > 0 ? lightSamples * area / lightArea : 1;
        l.samples = std::max(1, int(std::lround(std::sqrt(share))));
    }
    return lights;
}

// The piece of an emitter polygon that holds point y (a fan's triangle, by its areas)
const LightPiece* pieceOf(const std::vector<LightPiece>& lights, int surface, int polygon,
                          const point3& y) {
    const LightPiece* found = nullptr;
    for (const LightPiece& l : lights) {
        if (l.surface != surface || l.polygon != polygon) continue;
        if (!found) found = &l;
        if (l.c != l.d) return &l;
        const double whole = glm::length(glm::cross(l.b - l.a, l.c - l.a));
        const double parts = glm::length(glm::cross(l.a - y, l.b - y)) +
                             glm::length(glm::cross(l.b - y, l.c - y)) +
                             glm::length(glm::cross(l.c - y, l.a - y));
        if (parts <= whole * (1 + 1e-9)) return &l;
    }
    return found;
}

// Each vertex: the first element that uses it (its normal and surface), the sum of the pulls
// towards its elements' centres, and its neighbours along their edges.
struct VertexPlaces {
    std::vector<int> owner;
    std::vector<vec3> inward;
    std::vector<std::vector<int>> neighbours;
};

VertexPlaces vertexPlaces(const Mesh& mesh) {
    const size_t nv = mesh.vertices.size();
    VertexPlaces p{std::vector<int>(nv, -1), std::vector<vec3>(nv, vec3(0)),
                   std::vector<std::vector<int>>(nv)};
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Element& el = mesh.elements[e];
        point3 centre(0);
        for (int k = 0; k < el.cornerCount; ++k)
            centre += mesh.vertices[size_t(el.corners[size_t(k)])];
        centre /= double(el.cornerCount);
        for (int k = 0; k < el.cornerCount; ++k) {
            const int v = el.corners[size_t(k)];
            if (p.owner[size_t(v)] < 0) p.owner[size_t(v)] = int(e);
            p.inward[size_t(v)] += centre - mesh.vertices[size_t(v)];
            p.neighbours[size_t(v)].push_back(el.corners[size_t((k + 1) % el.cornerCount)]);
            p.neighbours[size_t(v)].push_back(
                el.corners[size_t((k + el.cornerCount - 1) % el.cornerCount)]);
        }
    }
    return p;
}

// What one pass of the gather reads: the scene's emitters, the element mesh and its two casters,
// the vertices' places, and the ray counts.
struct Gatherer {
    const Mesh& mesh;
    const std::vector<LightPiece>& lights;
    const RayCaster& caster;  // every element: a hit names the element
    const RayCaster& shadows; // the elements that do not emit
    const VertexPlaces& places;
    double lift;
    int side, earlySide, passes; // indirect rays: side² (the last pass), earlySide² (the others)
    std::uint64_t seed;

    // Vertex v nudged into its elements (a vertex on an outline or a corner), in their plane: at
    // an inner vertex the elements' pulls cancel, and what is left of their sum is rounding,
    // pointing anywhere (off the plane, behind it, where every ray meets the surface's own back
    // and the vertex would be taken as buried); then lifted off the plane.
    point3 gatherPoint(size_t v, const Element& el) const {
        const vec3 n = el.normal;
        const double scale = std::sqrt(el.area);
        const vec3 pull = places.inward[v] - glm::dot(places.inward[v], n) * n;
        const double len = glm::length(pull);
        return mesh.vertices[v] + (len > 1e-6 * scale ? 1e-3 * scale / len * pull : vec3(0)) +
               lift * n;
    }

    // The emitters' light at x (normal n), k x k stratified shadow rays per piece, weighted by
    // the balance heuristic against the cosine rays, which also meet emitters.
    Rgb direct(const point3& x, const vec3& n, std::uint64_t& s, double& rays) const {
        Rgb direct(0);
        for (const LightPiece& l : lights) {
            const int k = l.samples;
            Rgb sum(0);
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) {
                    const double su = (i + uniform01(s)) / k, tv = (j + uniform01(s)) / k;
                    const point3 y = l.at(su, tv);
                    vec3 d = y - x;
                    const double r2 = glm::dot(d, d), r = std::sqrt(r2);
                    if (!(r > 0)) continue;
                    d /= r;
                    const double cx = glm::dot(n, d), cy = -glm::dot(l.normal, d);
                    if (cx <= 0 || cy <= 0) continue;
                    ++rays;
                    if (shadows.occluded(x, d, 0, r)) continue;
                    const double fl = k * k * r2 / (cy * l.area), fc = side * side * cx / pi;
                    sum += l.emission * (cx * cy / (pi * r2) * l.jacobian(su, tv) * fl / (fl + fc));
                }
            direct += sum / double(k * k);
        }
        return direct;
    }

    // One bounce from the solved elements Bin, by rows x rows stratified cosine rays: a front
    // face gives its B - E, an emitter met also its light weighted against the light samples (the
    // balance heuristic's weights keep the last pass's count in every pass, so that they add to 1
    // with the direct light's, computed once: any fixed weights leave the estimate unbiased
    // whatever the rays). `back` counts the rays that met a back face.
    Rgb indirect(const point3& x, const vec3& n, int rows, const std::vector<Radiosity>& Bin,
                 std::uint64_t& s, double& rays, int& back) const {
        const ShadingBasis basis = shadingBasis(n);
        const vec3 &t1 = basis.t1, &t2 = basis.t2;
        Rgb indirect(0);
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < rows; ++i) {
                const vec3 d = cosineDirection(n, t1, t2, (i + uniform01(s)) / rows,
                                               (j + uniform01(s)) / rows);
                ++rays;
                const auto hit = caster.intersect(x, d, 0, 1e30);
                if (!hit) continue;
                const Element& h = mesh.elements[size_t(hit->polygon)];
                if (glm::dot(h.normal, d) >= 0) {
                    ++back;
                    continue;
                }
                indirect += Bin[size_t(hit->polygon)] - mesh.emission(h);
                const Rgb em = mesh.emission(h);
                if (em.r > 0 || em.g > 0 || em.b > 0) {
                    const point3 y = x + hit->t * d;
                    const LightPiece* l = pieceOf(lights, h.surface, h.polygon, y);
                    if (!l) continue;
                    const double r2 = hit->t * hit->t, cy = -glm::dot(l->normal, d);
                    const double cx = glm::dot(n, d);
                    if (cy <= 0 || cx <= 0) continue;
                    const double fl = l->samples * l->samples * r2 / (cy * l->area),
                                 fc = side * side * cx / pi;
                    indirect += em * (fc / (fl + fc));
                }
            }
        return indirect / double(rows * rows);
    }

    // Vertex v alone, as the last pass gathers it (its direct light and side² indirect rays);
    // its own stream, apart from the passes' streams.
    Radiosity single(size_t v, const std::vector<Radiosity>& Bin, char& buried,
                     double& rays) const {
        const Element& el = mesh.elements[size_t(places.owner[v])];
        const point3 x = gatherPoint(v, el);
        std::uint64_t s = streamSeed(seed + 104729, v);
        int back = 0;
        const Rgb d = direct(x, el.normal, s, rays);
        const Rgb bounce = indirect(x, el.normal, side, Bin, s, rays, back);
        buried = back * 2 > side * side;
        return mesh.emission(el) + mesh.rho(el) * (d + bounce);
    }

    // One pass over every vertex: out[v], and buried[v] when most of its rays met back faces.
    // The direct light is the same in every pass: computed in the first, kept in directAt.
    void pass(int pass, const std::vector<Radiosity>& Bin, std::vector<Radiosity>& out,
              std::vector<char>& buried, std::vector<Rgb>& directAt,
              std::vector<double>& rayCount) const {
        parallelFor(mesh.vertices.size(), [&](size_t v) {
            if (places.owner[v] < 0) return;
            const Element& el = mesh.elements[size_t(places.owner[v])];
            const point3 x = gatherPoint(v, el);
            std::uint64_t s = streamSeed(seed + std::uint64_t(pass) * 7919, v);
            double rays = 0;
            if (pass == 0) directAt[v] += direct(x, el.normal, s, rays);
            const int rows = pass + 1 < passes ? earlySide : side;
            int back = 0;
            const Rgb bounce = indirect(x, el.normal, rows, Bin, s, rays, back);
            out[v] = mesh.emission(el) + mesh.rho(el) * (directAt[v] + bounce);
            buried[v] = back * 2 > rows * rows;
            rayCount[v] += rays;
        });
    }
};

} // namespace

size_t repairBuriedVertices(const std::vector<std::vector<int>>& neighbours,
                            std::vector<char>& buried, std::vector<Radiosity>& out) {
    size_t count = 0;
    for (char b : buried) count += b != 0;
    for (int sweep = 0; sweep < 64; ++sweep) {
        bool changed = false, left = false;
        std::vector<char> next = buried;
        for (size_t v = 0; v < buried.size(); ++v) {
            if (!buried[v]) continue;
            Radiosity sum(0);
            int n = 0;
            for (int u : neighbours[v])
                if (!buried[size_t(u)]) sum += out[size_t(u)], ++n;
            if (n > 0) {
                out[v] = sum / double(n);
                next[v] = 0;
                changed = true;
            } else {
                left = true;
            }
        }
        buried = next;
        if (!changed || !left) break;
    }
    return count;
}

namespace {

// The emitters' pieces and the two casters a gather reads, for one mesh.
struct GatherScene {
    std::vector<LightPiece> lights;
    RayCaster caster, shadows;
    VertexPlaces places;
};

GatherScene gatherScene(const Scene& scene, const Mesh& mesh, const FinalGatherOptions& options) {
    const std::vector<Polygon> polys = elementPolygons(mesh);
    // Shadow rays end on an emitter: cast against the other elements only, so that a ray
    // grazing the emitter's own plane is not stopped by it in the kernel's single precision
    std::vector<Polygon> blockers;
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Rgb em = mesh.emission(mesh.elements[e]);
        if (!(em.r > 0 || em.g > 0 || em.b > 0)) blockers.push_back(polys[e]);
    }
    return {lightPieces(scene, options.lightSamples), RayCaster(polys), RayCaster(blockers),
            vertexPlaces(mesh)};
}

} // namespace

void regatherVertices(const Scene& scene, const Mesh& mesh,
                      const std::vector<Radiosity>& elementRadiosity, const std::vector<char>& todo,
                      const FinalGatherOptions& options, std::vector<Radiosity>& vertexRadiosity) {
    const GatherScene g = gatherScene(scene, mesh, options);
    const int side = std::max(1, int(std::lround(std::sqrt(double(options.indirectRays)))));
    const Gatherer gather{
        mesh, g.lights, g.caster, g.shadows,   g.places, 1e-5 * scene.bounds().diagonal(),
        side, side,     1,        options.seed};
    vertexRadiosity.resize(mesh.vertices.size(), Radiosity(0));
    std::vector<char> buried(mesh.vertices.size(), 0);
    parallelFor(mesh.vertices.size(), [&](size_t v) {
        if (!todo[v] || g.places.owner[v] < 0) return;
        double rays = 0;
        vertexRadiosity[v] = gather.single(v, elementRadiosity, buried[v], rays);
    });
    repairBuriedVertices(g.places.neighbours, buried, vertexRadiosity);
}

size_t refineGathered(const Scene& scene, Mesh& mesh, std::vector<Radiosity>& B,
                      std::vector<Radiosity>& vertexRadiosity, const FinalGatherOptions& options,
                      const AdaptiveOptions& adaptive) {
    std::vector<Radiosity> cornerMean(mesh.elements.size(), Radiosity(0));
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Element& el = mesh.elements[e];
        for (int k = 0; k < el.cornerCount; ++k)
            cornerMean[e] += vertexRadiosity[size_t(el.corners[size_t(k)])];
        cornerMean[e] /= double(el.cornerCount);
    }
    const size_t before = mesh.vertices.size();
    const Refinement r = subdivide(mesh, cornerMean, adaptive);
    if (r.split == 0) return 0;
    B = inheritRadiosity(B, r);
    std::vector<char> todo(mesh.vertices.size(), 0);
    std::fill(todo.begin() + std::ptrdiff_t(before), todo.end(), 1);
    regatherVertices(scene, mesh, inheritRadiosity(cornerMean, r), todo, options, vertexRadiosity);
    return r.split;
}

std::vector<Radiosity> gatherAtVertices(const Scene& scene, const Mesh& mesh,
                                        const std::vector<Radiosity>& B,
                                        const FinalGatherOptions& options,
                                        FinalGatherStats* stats) {
    const Stopwatch clock;
    const size_t nv = mesh.vertices.size(), ne = mesh.elements.size();
    const std::vector<LightPiece> lights = lightPieces(scene, options.lightSamples);
    const std::vector<Polygon> polys = elementPolygons(mesh);
    const RayCaster caster(polys);
    // Shadow rays end on an emitter: cast against the other elements only, so that a ray
    // grazing the emitter's own plane is not stopped by it in the kernel's single precision
    std::vector<Polygon> blockers;
    for (size_t e = 0; e < ne; ++e) {
        const Rgb em = mesh.emission(mesh.elements[e]);
        if (!(em.r > 0 || em.g > 0 || em.b > 0)) blockers.push_back(polys[e]);
    }
    const RayCaster shadows(blockers);
    const VertexPlaces places = vertexPlaces(mesh);
    const int side = std::max(1, int(std::lround(std::sqrt(double(options.indirectRays)))));
    const int earlySide =
        options.earlyIndirectRays > 0
            ? std::clamp(int(std::lround(std::sqrt(double(options.earlyIndirectRays)))), 1, side)
            : side;
    const Gatherer gather{mesh,        lights,    caster,
                          shadows,     places,    1e-5 * scene.bounds().diagonal(),
                          side,        earlySide, std::max(1, options.passes),
                          options.seed};
    std::vector<Radiosity> out(nv, Radiosity(0));
    std::vector<char> buried(nv, 0);
    std::vector<double> rayCount(nv, 0);
    std::vector<Rgb> directAt(nv, Rgb(0));
    size_t buriedCount = 0;
    std::vector<Radiosity> solved = B; // the element radiosities the indirect bounce reads
    for (int pass = 0; pass < gather.passes; ++pass) {
        if (pass > 0)
            for (size_t e = 0; e < ne; ++e) {
                const Element& el = mesh.elements[e];
                Radiosity sum(0);
                for (int k = 0; k < el.cornerCount; ++k) sum += out[size_t(el.corners[size_t(k)])];
                solved[e] = sum / double(el.cornerCount);
            }
        gather.pass(pass, solved, out, buried, directAt, rayCount);
        buriedCount = repairBuriedVertices(places.neighbours, buried, out);
    }
    if (stats) {
        stats->seconds = clock.seconds();
        stats->rays = 0;
        for (double r : rayCount) stats->rays += r;
        stats->vertices = nv;
        stats->buried = buriedCount;
    }
    return out;
}

} // namespace rad
