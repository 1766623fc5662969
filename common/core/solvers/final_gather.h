// The final gather (course step 8, done with rays): the radiosity at each display vertex,
// gathered at that very point rather than averaged from the elements around it.
//   B(x) = E(x) + rho(x) * (H_direct(x) + H_indirect(x))
//  - H_direct: the emitters' light, sampled on every emitting polygon of the scene at stratified
//    points (bilinear over each quad or triangle of its fan, weighted by the map's Jacobian, so
//    the estimate is unbiased for any convex polygon) with one shadow ray each: exact shadows
//    and contact shadows at the points displayed, however the mesh falls;
//  - H_indirect: one bounce from the solved elements, by stratified cosine-distributed rays: a
//    ray that meets an element's front takes its reflected radiosity B - E (the emitted part is
//    already in H_direct); a back face gives nothing.
// With passes > 1 the gather repeats on its own result (see FinalGatherOptions::passes).
// Vertices buried in a closed solid (on a floor under a block: most of their rays meet back
// faces) take the mean of their unburied neighbours on the same flat piece, so that no
// darkness bleeds out from under the block. Rays cast through core/geometry/ray_caster.h, the
// vertices spread over the cores (core/base/parallel_for.h); each vertex has its own random
// stream, so the result does not depend on the thread count.
#pragma once

#include "core/mesh/adaptive.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"

#include <cstdint>
#include <vector>

namespace rad {

struct FinalGatherOptions {
    int lightSamples = 64;  // shadow rays per vertex, over all emitters (stratified per polygon)
    int indirectRays = 256; // cosine-distributed rays per vertex (stratified, a square)
    // The indirect rays of each pass before the last, at most indirectRays: those passes only
    // feed the last one's bounce, where each vertex reads hundreds of elements (each the mean of
    // its corners), so their noise arrives averaged (and times rho). 0: indirectRays.
    int earlyIndirectRays = 64;
    std::uint64_t seed = 1;
    // Gathers in turn: each after the first takes its element radiosities from the previous
    // gather (an element: the mean of its corners), so the one bounce it adds is itself
    // gathered, and less of the solution's own error reaches the result.
    int passes = 2;
};

struct FinalGatherStats {
    double seconds = 0;
    double rays = 0;
    size_t vertices = 0, buried = 0;
};

// Per mesh vertex (Mesh::vertices), the gathered radiosity; `elementRadiosity` is the solution.
// Vertices no element uses get 0.
std::vector<Radiosity> gatherAtVertices(const Scene& scene, const Mesh& mesh,
                                        const std::vector<Radiosity>& elementRadiosity,
                                        const FinalGatherOptions& options,
                                        FinalGatherStats* stats = nullptr);

// Gathers the vertices marked in `todo` only, as the last pass does (the bounce read from
// elementRadiosity); the others keep their values. vertexRadiosity grows to the mesh's vertices.
void regatherVertices(const Scene& scene, const Mesh& mesh,
                      const std::vector<Radiosity>& elementRadiosity, const std::vector<char>& todo,
                      const FinalGatherOptions& options, std::vector<Radiosity>& vertexRadiosity);

// After a gather: the display refined where it interpolates across a change the gather found.
// Each element's value is taken as the mean of its gathered corners; step 10's criterion
// (core/mesh/adaptive.h, `adaptive`) splits the neighbours that differ, and only the new
// vertices are gathered. B (per element) is carried to the children. Returns the splits.
size_t refineGathered(const Scene& scene, Mesh& mesh, std::vector<Radiosity>& B,
                      std::vector<Radiosity>& vertexRadiosity, const FinalGatherOptions& options,
                      const AdaptiveOptions& adaptive);

// The buried vertices' repair: each vertex marked in `buried` whose neighbours (along its
// elements' edges) include unburied ones takes their mean in `out` and is unmarked; sweeps repeat
// (at most 64) while some change and some are left, so the mean reaches inward. Returns how many
// were marked at the start.
size_t repairBuriedVertices(const std::vector<std::vector<int>>& neighbours,
                            std::vector<char>& buried, std::vector<Radiosity>& out);

} // namespace rad
