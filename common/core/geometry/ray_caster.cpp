// RayCaster through Embree: the default backend (RAD_RAY_BACKEND=embree). ray_caster_bvh.cpp is
// the other; common/CMakeLists.txt compiles exactly one of the two.
#include "core/geometry/ray_caster.h"

#include "core/base/check.h"

#include <embree3/rtcore.h>

#include <limits>
#include <new>
#include <stdexcept>

namespace rad {

namespace {

// Embree reports its own failures through the device's error code. Out of memory is what it is
// everywhere else, std::bad_alloc (exit 4); anything else (invalid arguments) nothing valid
// polygons can cause: a failure of the program, thrown once checked.
void checkDevice(RTCDevice device, const char* what) {
    const RTCError code = rtcGetDeviceError(device);
    if (code == RTC_ERROR_OUT_OF_MEMORY) throw std::bad_alloc();
    if (code != RTC_ERROR_NONE)
        throw std::runtime_error(std::string("ray-casting kernel (Embree) failed ") + what +
                                 ": error " + std::to_string(int(code)));
}

// The context Embree hands to the filter: which polygons a query skips.
struct SkipContext {
    RTCIntersectContext base; // first, so Embree's pointer is ours
    const std::vector<int>* polygonOfTriangle;
    int skip1, skip2;
};

void skipPolygons(const RTCFilterFunctionNArguments* args) {
    const auto* ctx = reinterpret_cast<const SkipContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        const int polygon = (*ctx->polygonOfTriangle)[prim];
        if (polygon == ctx->skip1 || polygon == ctx->skip2) args->valid[i] = 0;
    }
}

} // namespace

struct RayCaster::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<int> polygonOfTriangle;
    size_t polygons = 0;

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }

    void context(SkipContext& ctx, int skip1, int skip2) const {
        rtcInitIntersectContext(&ctx.base);
        ctx.polygonOfTriangle = &polygonOfTriangle;
        ctx.skip1 = skip1;
        ctx.skip2 = skip2;
        if (skip1 >= 0 || skip2 >= 0) ctx.base.filter = skipPolygons;
    }
};

RayCaster::RayCaster(const std::vector<Polygon>& polygons) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.polygons = polygons.size();
    m.device = rtcNewDevice("verbose=0");
    if (!m.device) {
        checkDevice(nullptr, "making its device"); // the error of a device not made
        throw std::runtime_error("ray-casting kernel (Embree): no device");
    }
    m.scene = rtcNewScene(m.device);
    rtcSetSceneFlags(m.scene,
                     RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
    rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);

    size_t vertexCount = 0, triangleCount = 0;
    for (const Polygon& p : polygons) {
        vertexCount += p.vertices.size();
        triangleCount += p.vertices.size() - 2;
    }
    RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          std::max<size_t>(vertexCount, 1)));
    auto* tri = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), std::max<size_t>(triangleCount, 1)));
    m.polygonOfTriangle.reserve(triangleCount);
    unsigned base = 0;
    for (size_t p = 0; p < polygons.size(); ++p) {
        const auto& vs = polygons[p].vertices;
        for (const point3& x : vs) *v++ = float(x.x), *v++ = float(x.y), *v++ = float(x.z);
        for (unsigned k = 1; k + 1 < vs.size(); ++k) { // a fan: the polygons are convex
            *tri++ = base, *tri++ = base + k, *tri++ = base + k + 1;
            m.polygonOfTriangle.push_back(int(p));
        }
        base += unsigned(vs.size());
    }
    if (triangleCount > 0) {
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(m.scene, geometry);
    }
    rtcReleaseGeometry(geometry);
    rtcCommitScene(m.scene);
    checkDevice(m.device, "building the hierarchy");
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

namespace {
void fillRay(RTCRay& r, const point3& o, const vec3& d, double tMin, double tMax) {
    RAD_CHECK(RayCaster::traceable(o, d, tMin, tMax),
              "a ray of finite origin and direction within 1.844e18 (RayCaster's rules)");
    r.org_x = float(o.x), r.org_y = float(o.y), r.org_z = float(o.z);
    r.dir_x = float(d.x), r.dir_y = float(d.y), r.dir_z = float(d.z);
    r.tnear = float(tMin);
    r.tfar = tMax >= double(std::numeric_limits<float>::max())
                 ? std::numeric_limits<float>::infinity()
                 : float(tMax);
    r.time = 0;
    r.mask = ~0u;
    r.id = 0;
    r.flags = 0;
}
} // namespace

std::optional<RayHit> RayCaster::intersect(const point3& o, const vec3& d, double tMin, double tMax,
                                           int ignore) const {
    SkipContext ctx;
    impl_->context(ctx, ignore, -1);
    RTCRayHit rh;
    fillRay(rh.ray, o, d, tMin, tMax);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &ctx.base, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return RayHit{impl_->polygonOfTriangle[rh.hit.primID], double(rh.ray.tfar)};
}

bool RayCaster::occluded(const point3& o, const vec3& d, double tMin, double tMax, int ignore,
                         int ignore2) const {
    SkipContext ctx;
    impl_->context(ctx, ignore, ignore2);
    RTCRay r;
    fillRay(r, o, d, tMin, tMax);
    rtcOccluded1(impl_->scene, &ctx.base, &r);
    return r.tfar < 0; // Embree sets tfar to -inf when something blocks the ray
}

size_t RayCaster::polygonCount() const {
    return impl_->polygons;
}
size_t RayCaster::triangleCount() const {
    return impl_->polygonOfTriangle.size();
}

std::string RayCaster::kernelName() {
    return "Embree " RTC_VERSION_STRING;
}

} // namespace rad
