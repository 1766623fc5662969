#include "core/render/two_pass.h"

#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/base/stopwatch.h"
#include "core/geometry/shading_normal.h"
#include "core/mesh/vertex_radiosity.h"
#include "core/render/path_tracer.h"
#include "core/render/render_rows.h"
#include "core/render/specular_bounce.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace rad {

TwoPassRenderer::TwoPassRenderer(const Scene& scene, const Mesh& mesh,
                                 const std::vector<Radiosity>& elementRadiosity)
    : scene_(scene), mesh_(mesh), vertexB_(vertexRadiosity(mesh, elementRadiosity)),
      caster_(elementPolygons(mesh)) {
    specular_.reserve(mesh.elements.size());
    for (const Element& e : mesh.elements)
        specular_.push_back(scene.materialOf(scene.surfaces[size_t(e.surface)]).specular);
    // The polygon whose vertex normals shade each element: the one it was cut from, or (two
    // triangles joined into one quad take the first's index) the polygon of its surface that
    // holds its centre.
    normalSource_.assign(mesh.elements.size(), -1);
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        const Surface& s = scene.surfaces[size_t(e.surface)];
        if (s.normals.empty() || specular_[i].kind == SpecularKind::none) continue;
        int best = e.polygon;
        auto inside = [&](int p) {
            const Polygon& poly = s.polygons[size_t(p)];
            return fanInsideness(poly.vertices, poly.normal, e.centre);
        };
        if (best < 0 || inside(best) < -1e-9)
            for (size_t p = 0; p < s.polygons.size(); ++p)
                if (glm::dot(s.polygons[p].normal, e.normal) > 1 - 1e-9 &&
                    (best < 0 || inside(int(p)) > inside(best)))
                    best = int(p);
        if (best >= 0 && !s.normalsOf(size_t(best)).empty()) normalSource_[i] = best;
    }
    far_ = 2 * scene.bounds().diagonal();
    lift_ = 1e-5 * scene.bounds().diagonal();
}

Rgb TwoPassRenderer::gouraudRadiance(int element, const point3& x) const {
    const Element& el = mesh_.elements[size_t(element)];
    auto at = [&](int k) { return mesh_.vertices[size_t(el.corners[size_t(k)])]; };
    auto b = [&](int k) { return vertexB_[size_t(el.corners[size_t(k)])]; };
    // A quad is two triangles (0 1 2) and (0 2 3), as the display draws it.
    glm::dvec3 w = barycentric(x, at(0), at(1), at(2), el.normal);
    int third = 2, second = 1;
    if (el.cornerCount == 4 && std::min({w.x, w.y, w.z}) < 0) {
        const glm::dvec3 w2 = barycentric(x, at(0), at(2), at(3), el.normal);
        if (std::min({w2.x, w2.y, w2.z}) > std::min({w.x, w.y, w.z})) w = w2, second = 2, third = 3;
    }
    w = glm::clamp(w, 0.0, 1.0);
    w /= (w.x + w.y + w.z);
    return (w.x * b(0) + w.y * b(second) + w.z * b(third)) / pi;
}

vec3 TwoPassRenderer::shadingNormal(int element, const point3& x) const {
    const Element& el = mesh_.elements[size_t(element)];
    const int p = normalSource_[size_t(element)];
    if (p < 0) return el.normal;
    const Surface& s = scene_.surfaces[size_t(el.surface)];
    return interpolatedNormal(s.polygons[size_t(p)].vertices, s.normalsOf(size_t(p)), el.normal, x);
}

Rgb TwoPassRenderer::trace(const point3& o, const vec3& d, int ignore, int depth, double weight,
                           const TwoPassOptions& options, double& rays, std::uint64_t& state,
                           std::vector<RaySegment>* tree, RaySegment::Kind kind) const {
    ++rays;
    const auto hit = caster_.intersect(o, d, 0, 1e30, ignore);
    size_t segment = 0;
    if (tree) {
        segment = tree->size();
        RaySegment s;
        s.kind = kind, s.from = o, s.weight = weight, s.depth = depth;
        s.to = hit ? o + hit->t * d : o + far_ * d;
        s.escaped = !hit;
        s.element = hit ? hit->polygon : -1;
        tree->push_back(s);
    }
    if (!hit) return {0, 0, 0};
    const int e = hit->polygon;
    const point3 x = o + hit->t * d;
    const Element& el = mesh_.elements[size_t(e)];
    const double dn = glm::dot(el.normal, d);
    const Specular& sp = specular_[size_t(e)];
    const bool mirror = sp.kind == SpecularKind::mirror, glass = sp.kind == SpecularKind::glass;
    const bool glossy = sp.kind == SpecularKind::glossy;
    if (!mirror && !glass) {
        if (dn >= 0) return {0, 0, 0}; // the back of a diffuse surface is black
        if (tree) (*tree)[segment].diffuse = true;
        Rgb out = gouraudRadiance(e, x);
        if (glossy && depth < options.maxDepth)
            out += glossyLight(x, d, e, depth, weight, options, rays, state, tree);
        return out;
    }
    if (depth >= options.maxDepth) return {0, 0, 0};
    // A new ray leaves from just off the surface, on its side: Embree works in float, and a
    // neighbouring element of the same plane would otherwise be met again at t close to 0.
    auto from = [&](const vec3& dir) {
        return x + (glm::dot(dir, el.normal) > 0 ? lift_ : -lift_) * el.normal;
    };
    // Reflection and refraction turn about the shading normal (specular_bounce.h).
    const vec3 ns = shadingNormal(e, x);
    Rgb out{0, 0, 0};
    if (mirror) {
        if (dn >= 0) return {0, 0, 0};
        out = gouraudRadiance(e, x); // a mirror's own diffuse part (0 for a pure mirror)
        const double w = weight * maxBand(sp.ks);
        if (w >= options.minWeight) {
            const vec3 r = mirrorDirection(d, el.normal, ns);
            out += sp.ks * trace(from(r), r, e, depth + 1, w, options, rays, state, tree,
                                 RaySegment::reflected);
        }
        return out;
    }
    const GlassSplit split = glassSplit(d, el.normal, ns, sp.ior);
    const double f = split.reflectance;
    if (weight * f >= options.minWeight)
        out += f * trace(from(split.reflected), split.reflected, e, depth + 1, weight * f, options,
                         rays, state, tree, RaySegment::reflected);
    if (f < 1) {
        const Rgb filter = split.entering ? sp.tf : Rgb(1, 1, 1);
        const double w = weight * (1 - f) * maxBand(filter);
        if (w >= options.minWeight)
            out += (1 - f) * filter *
                   trace(from(split.refracted), split.refracted, e, depth + 1, w, options, rays,
                         state, tree, RaySegment::refracted);
    }
    return out;
}

Rgb TwoPassRenderer::glossyLight(const point3& x, const vec3& d, int e, int depth, double weight,
                                 const TwoPassOptions& options, double& rays, std::uint64_t& state,
                                 std::vector<RaySegment>* tree) const {
    const Element& el = mesh_.elements[size_t(e)];
    const Specular& sp = specular_[size_t(e)];
    const double w = weight * maxBand(sp.ks);
    if (w < options.minWeight) return {0, 0, 0};
    const vec3 ngf = el.normal; // the front: the back of a glossy surface was black
    const vec3 nsf = facingShadingNormal(d, el.normal, shadingNormal(e, x));
    const vec3 r = mirrorDirection(d, el.normal, nsf);
    const int n = depth == 0 ? std::max(1, options.glossySamples) : 1;
    Rgb sum{0, 0, 0};
    for (int k = 0; k < n; ++k) {
        // Stratified in the first coordinate (cos alpha) over the n samples.
        const vec3 dir = phongLobeDirection(r, sp.ns, (k + uniform01(state)) / n, uniform01(state));
        const double lobe = phongLobeWeight(dir, ngf, nsf, sp.ns);
        if (!(lobe > 0)) continue;
        sum += lobe * trace(x + lift_ * ngf, dir, e, depth + 1, w * lobe, options, rays, state,
                            tree, RaySegment::reflected);
    }
    return sp.ks * sum / double(n);
}

Rgb TwoPassRenderer::radiance(const point3& o, const vec3& d, const TwoPassOptions& options,
                              double& rays) const {
    std::uint64_t state = options.seed;
    return radiance(o, d, options, rays, state);
}

Rgb TwoPassRenderer::radiance(const point3& o, const vec3& d, const TwoPassOptions& options,
                              double& rays, std::uint64_t& state) const {
    return trace(o, d, -1, 0, 1, options, rays, state, nullptr, RaySegment::eye);
}

std::vector<RaySegment> TwoPassRenderer::rayTree(const point3& o, const vec3& d,
                                                 const TwoPassOptions& options) const {
    std::vector<RaySegment> tree;
    double rays = 0;
    std::uint64_t state = options.seed;
    trace(o, d, -1, 0, 1, options, rays, state, &tree, RaySegment::eye);
    return tree;
}

vec3 TwoPassRenderer::pixelDirection(const Camera& camera, int width, int height, double px,
                                     double py) {
    return EyeRays(camera, width, height).direction(px, py);
}

double TwoPassRenderer::renderRows(const Camera& camera, const TwoPassOptions& options,
                                   ImageF& image, int rowBegin, int rowEnd) const {
    const int w = options.width, h = options.height;
    if (image.width != w || image.height != h) image = ImageF(w, h);
    rowBegin = std::clamp(rowBegin, 0, h), rowEnd = std::clamp(rowEnd, rowBegin, h);
    const EyeRays eye(camera, w, h);
    auto sample = [&](double px, double py, std::uint64_t& state, double& rays) {
        return radiance(camera.eye, eye.direction(px, py), options, rays, state);
    };
    return renderPixelRows(image, rowBegin, rowEnd, options.samplesPerPixel, options.seed, sample,
                           [](int) {});
}

TwoPassImage TwoPassRenderer::render(const Camera& camera, const TwoPassOptions& options,
                                     const std::function<void(double)>& progress) const {
    Stopwatch clock;
    TwoPassImage out;
    const int w = options.width, h = options.height;
    out.radiance = ImageF(w, h);
    // All rows in one parallel loop; progress from the calling thread as its rows finish.
    const EyeRays eyeRays(camera, w, h);
    auto sample = [&](double px, double py, std::uint64_t& state, double& rays) {
        return radiance(camera.eye, eyeRays.direction(px, py), options, rays, state);
    };
    std::atomic<int> rowsDone{0};
    const std::thread::id caller = std::this_thread::get_id();
    Stopwatch sinceReport;
    auto afterRow = [&](int) {
        const int done = rowsDone.fetch_add(1) + 1;
        if (progress && std::this_thread::get_id() == caller && sinceReport.seconds() > 0.05) {
            progress(double(done) / h);
            sinceReport = Stopwatch();
        }
    };
    out.raysCast = renderPixelRows(out.radiance, 0, h, options.samplesPerPixel, options.seed,
                                   sample, afterRow);
    if (progress) progress(1.0);
    out.seconds = clock.seconds();
    if (!options.surfaceIds) return out;
    out.surface.assign(size_t(w) * size_t(h), -1);
    const EyeRays eye(camera, w, h);
    parallelFor(size_t(h), [&](size_t y) {
        for (int x = 0; x < w; ++x) {
            const auto hit =
                caster_.intersect(camera.eye, eye.direction(x + 0.5, double(y) + 0.5), 0, 1e30);
            if (hit)
                out.surface[y * size_t(w) + size_t(x)] =
                    mesh_.elements[size_t(hit->polygon)].surface;
        }
    });
    out.seconds = clock.seconds();
    return out;
}

ImageF TwoPassRenderer::radiosityView(const Camera& camera, int width, int height) const {
    ImageF image(width, height);
    const EyeRays eye(camera, width, height);
    parallelFor(size_t(height), [&](size_t y) {
        for (int x = 0; x < width; ++x) {
            const vec3 d = eye.direction(x + 0.5, double(y) + 0.5);
            const auto hit = caster_.intersect(camera.eye, d, 0, 1e30);
            if (!hit) continue;
            const int e = hit->polygon;
            if (glm::dot(mesh_.elements[size_t(e)].normal, d) >= 0) continue;
            const Rgb l = gouraudRadiance(e, camera.eye + hit->t * d);
            float* o = image.at(x, int(y));
            o[0] = float(l.r), o[1] = float(l.g), o[2] = float(l.b);
        }
    });
    return image;
}

} // namespace rad
