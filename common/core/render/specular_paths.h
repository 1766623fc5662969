// Extended form factors (Sillion and Puech 1989): the row of a shooting patch counts, beside the
// light it sends straight to each element (any FormFactorRow: the hemicube), the light that
// reaches an element by way of mirrors and through glass. Those paths are found by rays: from
// points on the patch, directions cosine-distributed (the diffuse emission), and a ray whose
// first hit is a mirror or glass continues there (weight Ks at a mirror; at glass reflection or
// refraction chosen with Fresnel's probabilities F and 1 - F, Tf on the way in), about the
// surface's shading normal, until it meets a diffuse front face: that element's factor gains
// weight / rays. Rays whose first hit is diffuse are the direct row's business and are not
// counted twice. The points: where the patch's unshot power is, when the solver says
// (Shooter::elementPower: each element in proportion to its dB A, uniform within it), else
// uniform on the patch; a patch lit unevenly (the floor under the glass sphere, its caustic)
// sends its light from where it is. The shooter's own elements are receivers too: a patch lights
// itself by way of a mirror or a sphere resting on it (the direct row skips them, since a flat
// patch never sees itself directly). Progressive radiosity shooting with these rows delivers the
// caustics (the glass sphere's light focused on the floor, the mirror's light thrown on the
// ceiling) into the radiosity solution, where they then light the rest of the room diffusely;
// the second pass of step 13 reads them with the rest of B.
//
// The estimate is Monte Carlo (noise falls as 1/sqrt(rays)); Ks and Tf enter by their mean over
// the bands (a row is one number per receiver). Deterministic for a given seed and shot order.
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/geometry/ray_caster.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace rad {

// Progressive shooting takes the patches by unshot power, largest first: the first shots (the
// emitters) carry most of the light and get `rays` each; shot k > fullShots gets
// rays * fullShots / k (the power it carries falls about as fast), never fewer than minRays.
struct SpecularPathOptions {
    int rays = 16384; // rays per shooting patch, for the first fullShots shots
    int fullShots = 8;
    int minRays = 256;
    std::uint64_t seed = 1;
};

class SpecularPathRow : public FormFactorRow {
  public:
    // `scene` and `mesh` (meshed from it) must outlive the row; `direct` (the hemicube row over
    // the same mesh) may be null when only specularRow is called.
    SpecularPathRow(const Scene& scene, const Mesh& mesh, std::unique_ptr<FormFactorRow> direct,
                    SpecularPathOptions options = {});
    size_t receiverCount() const override { return mesh_.elements.size(); }
    void computeRow(const Shooter& shooter, std::vector<double>& row) override;
    const char* name() const override { return "hemicube+specular-paths"; }

    // The specular part alone: row[j] = the fraction of the patch's diffuse emission that
    // reaches element j through at least one mirror or glass bounce (Monte Carlo).
    void specularRow(const Shooter& shooter, std::vector<double>& row);

  private:
    const Scene& scene_;
    const Mesh& mesh_;
    std::unique_ptr<FormFactorRow> direct_;
    SpecularPathOptions options_;
    RayCaster caster_; // over the elements
    double lift_ = 0;
    std::uint64_t shots_ = 0;
};

} // namespace rad
