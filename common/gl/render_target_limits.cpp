#include "gl/render_target_limits.h"

#include "gl/gl.h"

#include <algorithm>

namespace rad {

RenderTargetLimits renderTargetLimits() {
    GLint renderbuffer = 0;
    GLint viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    RenderTargetLimits limits;
    limits.maxSide = std::min({renderbuffer, viewport[0], viewport[1]});
    limits.maxPixels = std::min(maxFloatTargetPixels, long(limits.maxSide) * limits.maxSide);
    return limits;
}

std::string renderTargetProblem(int width, int height) {
    const RenderTargetLimits limits = renderTargetLimits();
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1 || width > limits.maxSide || height > limits.maxSide)
        return size + " is outside what this GL context allocates: 1 to " +
               std::to_string(limits.maxSide) + " pixels a side";
    if (long(width) * long(height) > limits.maxPixels)
        return size + " has " + std::to_string(long(width) * long(height)) +
               " pixels, above the limit of " + std::to_string(limits.maxPixels) +
               " (8192x8192) a float image may hold";
    return {};
}

} // namespace rad
