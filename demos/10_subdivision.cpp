// Step 10 — adaptive discretisation.
//
// In the library: core/mesh/adaptive.h (subdivide: the criterion and the split),
// core/solvers/pipeline.h (SolvePipeline::adaptivePass: split, then the solution continued).
//
// A uniform mesh is too coarse where the light changes fast (shadow edges, the corners under
// the light) and needlessly fine elsewhere. Start coarse, solve (progressive radiosity), then
// subdivide only where it matters: split two neighbouring elements in four when their
// radiosities differ by more than a threshold,
//     |Bᵢ − Bⱼ| > threshold × max(Bᵢ, Bⱼ)
// and continue the solution on the refined mesh (the new elements gather what was shot so far,
// then the patches shoot what is left). Each `space` is one such pass: the mesh overlay shows
// the refinement gathering along the blocks' shadows and the wall corners, the element count
// grows far slower than a uniform refinement would (×4 per pass). A smaller threshold refines
// more. A split element's neighbour left whole has a T-vertex on its edge: Gouraud shading
// interpolates it along that edge, so no crack shows.
//
// Keys: space one subdivision pass, + / - threshold, w mesh overlay, g flat / Gouraud;
// and the shell's keys (h lists them).
#include "core/display/camera_matrices.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/pipeline.h"
#include "gl/hemicube_renderer.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <memory>

namespace {

using namespace rad;

constexpr double patchSize = 110; // mm: the patches that shoot (never split)
constexpr double minSize = 6;     // mm: elements are never split below twice this

class SubdivisionDemo : public Demo {
  public:
    int courseStep() const override { return 10; }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.1);
        threshold_ = 0.45;
        passes_ = 0;
        lastSplit_ = 0;
        style_.shading = Shading::gouraud;
        style_.wireframe = true;
        style_.wireColour = Rgb(0.15);
        // The coarse start: one element per patch, solved.
        pipeline_.reset();
        PipelineOptions options;
        options.mesh = {patchSize, patchSize};
        pipeline_ = std::make_unique<SolvePipeline>(
            scene_, options, [](const Mesh& m) { return std::make_unique<HemicubeRow>(m); });
        pipeline_->start();
        pipeline_->solve();
        uniformElements_ = pipeline_->mesh().elements.size();
        style_.tonemap.exposure = equilibriumExposure(pipeline_->mesh());
        upload();
    }

    void step(App&) override {
        // One pass: split where neighbours differ, then continue the solution on the new mesh.
        AdaptiveOptions options;
        options.threshold = threshold_;
        options.minSize = minSize;
        lastSplit_ = pipeline_->adaptivePass(options).split;
        ++passes_;
        uniformElements_ *= 4;
        if (lastSplit_ > 0) upload();
    }

    bool key(App&, int k) override {
        if (k == '+' || k == '-') // used at the next space
            setBounded(threshold_, k == '+' ? threshold_ * 1.5 : threshold_ / 1.5, 0.01, 1.0);
        else if (k == 'w')
            style_.wireframe = !style_.wireframe;
        else if (k == 'g')
            style_.shading = style_.shading == Shading::flat ? Shading::gouraud : Shading::flat;
        else
            return false;
        return true;
    }

    Bounds subject(const App&) const override {
        return renderer_->bounds(); // the scene
    }

    void draw(App& app) override {
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
    }

    void overlay(App& app, Overlay& o) override {
        o.formula(app.tr("diviser i et j voisins si |Bᵢ − Bⱼ| > seuil × max(Bᵢ, Bⱼ)",
                         "split neighbours i and j if |Bᵢ − Bⱼ| > threshold × max(Bᵢ, Bⱼ)"));
        o.value(app.tr("seuil = ", "threshold = ") + app.number(threshold_, 3) +
                app.tr("   passes : ", "   passes: ") + std::to_string(passes_) +
                app.tr(", dernière : ", ", last: ") + std::to_string(lastSplit_) +
                app.tr(" éléments divisés", " elements split"));
        const Mesh& mesh = pipeline_->mesh();
        o.value(std::to_string(mesh.elements.size()) +
                app.tr(" éléments (uniforme aussi fin : ", " elements (uniform as fine: ") +
                std::to_string(uniformElements_) + app.tr("), ", "), ") +
                std::to_string(mesh.hanging.size()) + app.tr(" sommets en T", " T-vertices"));
        const Solver& solver = pipeline_->solver();
        o.value(app.tr("solution : ", "solution: ") + std::to_string(solver.iterations()) +
                app.tr(" tirs, énergie non émise ", " shots, unshot energy ") +
                app.number(100 * solver.measure(), 2) + " %");
    }

    std::vector<KeyHelp> keys() const override {
        return {{"espace", "une passe de subdivision", "one subdivision pass"},
                {"+ / -", "seuil plus grand / plus petit", "larger / smaller threshold"},
                {"w", "maillage affiché / caché", "show / hide the mesh"},
                {"g", "plat / Gouraud", "flat / Gouraud"}};
    }

  private:
    void upload() {
        renderer_ = std::make_unique<SceneRenderer>(pipeline_->mesh());
        showRadiosity(*renderer_, pipeline_->mesh(), pipeline_->solver().radiosity());
    }

    Scene scene_ = cornellBox();
    std::unique_ptr<SolvePipeline> pipeline_; // progressive radiosity, refined pass by pass
    std::unique_ptr<SceneRenderer> renderer_;
    SceneStyle style_;
    double threshold_ = 0.45;
    int passes_ = 0;
    size_t lastSplit_ = 0, uniformElements_ = 0;
};

} // namespace

RAD_DEMO_MAIN(SubdivisionDemo)
