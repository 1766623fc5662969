// What the current context can allocate for a float render target (the HDR image, course step
// 8): the largest side its renderbuffers and viewports take, and a bound on the pixels so that
// the RGBA32F read-back (16 bytes a pixel) stays well below the 2^31 bytes a GL provider may
// address with a 32-bit int (OSMesa's llvmpipe crashes in glReadPixels at 2^27 pixels).
#pragma once

#include <string>

namespace rad {

struct RenderTargetLimits {
    int maxSide = 0;    // GL_MAX_RENDERBUFFER_SIZE and GL_MAX_VIEWPORT_DIMS, the smaller
    long maxPixels = 0; // width x height, at most
};

// Every float target holds at most this many pixels (8192 x 8192: a 1 GiB read-back).
constexpr long maxFloatTargetPixels = 1L << 26;

// The limits of the current context (needs one current).
RenderTargetLimits renderTargetLimits();

// Empty when a width x height float target fits the current context, otherwise why not, with
// the limit in the sentence.
std::string renderTargetProblem(int width, int height);

} // namespace rad
