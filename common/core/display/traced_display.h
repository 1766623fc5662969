// The display of course step 8 without a GPU: one ray through each pixel's centre (through
// core/geometry/ray_caster.h) finds the element the Z-buffer would keep there, and the pixel
// takes what the GL display (gl/scene_renderer.h) draws at that point: the element's value
// (flat), or its vertex values interpolated barycentrically in the fan triangle (0, k, k + 1)
// holding the point, the triangles the GL path draws (Gouraud). A GPU interpolates
// perspective-correctly, which is the same barycentric interpolation on the surface, so the
// two pictures agree pixel for pixel away from the silhouettes (tests/core/traced_display_test).
//
// The command line draws its images this way: a solve that casts no hemicube then loads no GL
// at all (no context, no llvmpipe), and the picture costs one ray per pixel.
#pragma once

#include "core/display/camera.h"
#include "core/io/image.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

struct TracedDisplay {
    ImageF radiance;          // linear radiance, top row first; black where no element is seen
    std::vector<int> element; // per pixel (top row first): the element seen, -1 for none
};

struct TracedDisplayStyle {
    bool gouraud = true;             // vertex values interpolated; false: each element's own
    double valueToRadiance = 1 / pi; // radiance per unit value: B/pi for radiosities
};

// The picture of `mesh` seen by `camera` at width x height: elementValues per element (flat),
// vertexValues per vertex (Gouraud; the other list may be empty). The depth range is the GL
// display's (core/display/camera_matrices.h, depthRangeFor over the mesh's vertices). Throws
// std::invalid_argument when the list the shading reads has the wrong size.
TracedDisplay traceDisplay(const Mesh& mesh, const std::vector<Rgb>& elementValues,
                           const std::vector<Rgb>& vertexValues, const Camera& camera, int width,
                           int height, const TracedDisplayStyle& style = {});

} // namespace rad
