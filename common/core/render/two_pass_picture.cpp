#include "core/render/two_pass_picture.h"

#include "core/base/stopwatch.h"

#include <algorithm>

namespace rad {

bool TwoPassPicture::follow(const TwoPassRenderer* renderer, const Camera& camera, int width,
                            int height) {
    const Camera& c = camera_;
    if (renderer == renderer_ && width == options_.width && height == options_.height &&
        camera.eye == c.eye && camera.target == c.target && camera.up == c.up &&
        camera.fovYDegrees == c.fovYDegrees && !radiance_.rgb.empty())
        return false;
    renderer_ = renderer, camera_ = camera;
    options_.width = width, options_.height = height;
    radiance_ = ImageF(width, height);
    bytes_ = Image8(width, height);
    rows_ = 0, rays_ = 0;
    return true;
}

int TwoPassPicture::trace(double seconds, const Tonemap& tonemap) {
    if (!renderer_) return 0;
    const Stopwatch clock;
    const int begin = rows_;
    while (rows_ < options_.height && (rows_ == begin || clock.seconds() < seconds)) {
        const int end = std::min(rows_ + 16, options_.height);
        rays_ += renderer_->renderRows(camera_, options_, radiance_, rows_, end);
        rows_ = end;
    }
    for (int y = begin; y < rows_; ++y)
        for (int x = 0; x < options_.width; ++x) {
            const float* l = radiance_.at(x, y);
            std::uint8_t* p = bytes_.at(x, y);
            for (int band = 0; band < 3; ++band) p[band] = toByte(l[band], tonemap);
            p[3] = l[0] + l[1] + l[2] > 0 ? 255 : 0; // 0: nothing met
        }
    return rows_ - begin;
}

PixelRayTree pixelRayTree(const TwoPassRenderer* renderer, const point3& eye, const vec3& d,
                          const TwoPassOptions& options) {
    PixelRayTree out;
    if (!renderer) {
        RaySegment s;
        s.from = eye, s.to = eye + d;
        out.segments = {s};
        return out;
    }
    out.segments = renderer->rayTree(eye, glm::normalize(d), options);
    const std::vector<RaySegment>& tree = out.segments;
    for (size_t k = 0; k < tree.size(); ++k)
        if (tree[k].diffuse) {
            out.firstDiffuse = int(k);
            break;
        }
    // Near a mirror's centre the reflected ray heads back to the camera and leaves through the
    // box's opening (drawn as a short stroke cut at the view's edge); a ray that leaves the box
    // meets nothing.
    if (tree.size() < 2) return out;
    const vec3 in = tree[0].to - tree[0].from;
    for (const RaySegment& s : tree) {
        if (!s.escaped || s.kind == RaySegment::eye) continue;
        if (s.kind == RaySegment::reflected && glm::dot(s.to - s.from, in) < 0)
            out.note = PixelRayTree::backOut;
        else if (out.note == PixelRayTree::none)
            out.note = PixelRayTree::escaped;
    }
    return out;
}

} // namespace rad
