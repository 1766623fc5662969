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
// The course names a second criterion, the form factors: key c compares instead each element's
// form factor to the light (with occlusion), which gathers the mesh at the shadow edges of the
// direct light alone.
//
// Keys: space one subdivision pass, + / - threshold, c criterion, w mesh overlay, g flat / Gouraud;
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
    std::string code() const override { return "common/core/mesh/adaptive.h — subdivide()"; }

    void reset(App& app) override {
        app.animate(false);
        stopped_ = false;
        regathered_ = 0;
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.1);
        threshold_ = 0.45;
        formFactorCriterion_ = false;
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
        pipeline_->start(); // solved in draw(), a slice per frame (at once offscreen)
        if (app.offscreen()) pipeline_->solve();
        coarseElements_ = pipeline_->mesh().elements.size();
        coarseShots_ = pipeline_->solver().iterations();
        style_.tonemap.exposure = equilibriumExposure(pipeline_->mesh());
        upload();
        app.animate(!pipeline_->solver().converged());
    }

    void step(App& app) override {
        // One pass: split where neighbours differ, then continue the solution on the new mesh,
        // a slice per frame (all at once offscreen). A pass already running goes on.
        if (pipeline_->adaptivePassRunning() || !pipeline_->solver().converged()) return;
        AdaptiveOptions options;
        options.threshold = threshold_;
        options.minSize = minSize;
        const std::vector<Radiosity> toLight =
            formFactorCriterion_ ? formFactorsToLight() : std::vector<Radiosity>();
        lastSplit_ =
            pipeline_->beginAdaptivePass(options, formFactorCriterion_ ? &toLight : nullptr).split;
        ++passes_;
        stopped_ = false;
        if (lastSplit_ == 0) return;
        upload(); // the new mesh, the new elements showing their parent's radiosity
        if (app.offscreen()) finishSlice(app, 1e300);
        app.animate(pipeline_->adaptivePassRunning());
    }

    bool cancel(App& app) override { // Esc: the new elements not gathered keep their parent's B
        if (!pipeline_->adaptivePassRunning() || stopped_) return false;
        stoppedAt_ = pipeline_->adaptivePassRowsDone();
        stopped_ = true;
        pipeline_->stopAdaptivePass();
        finishSlice(app, 1e300);
        return true;
    }

    bool key(App&, int k) override {
        if (k == '+' || k == '-') // used at the next space
            setBounded(threshold_, k == '+' ? threshold_ * 1.5 : threshold_ / 1.5, 0.01, 1.0);
        else if (k == 'w')
            style_.wireframe = !style_.wireframe;
        else if (k == 'c') // used at the next space
            formFactorCriterion_ = !formFactorCriterion_;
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
        if (pipeline_->adaptivePassRunning()) finishSlice(app, 0.04);
        if (passes_ == 0 && !pipeline_->solver().converged()) { // the coarse solve, shot by shot
            pipeline_->solveFor(0.04);
            coarseShots_ = pipeline_->solver().iterations();
            showRadiosity(*renderer_, pipeline_->mesh(), pipeline_->solver().radiosity());
            app.animate(!pipeline_->solver().converged());
        }
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
    }

    void overlay(App& app, Overlay& o) override {
        if (formFactorCriterion_) // the course's other criterion: what each element sees
            o.formula(app.tr(
                "diviser i et j voisins si |F(i→L) − F(j→L)| > seuil × max (L : la lumière)",
                "split neighbours i and j if |F(i→L) − F(j→L)| > threshold × max (L: the light)"));
        else
            o.formula(app.tr("diviser i et j voisins si |Bᵢ − Bⱼ| > seuil × max(Bᵢ, Bⱼ)",
                             "split neighbours i and j if |Bᵢ − Bⱼ| > threshold × max(Bᵢ, Bⱼ)"));
        o.value(app.tr("seuil = ", "threshold = ") + app.number(threshold_, 3) +
                app.tr("   passes : ", "   passes: ") + std::to_string(passes_) +
                (passes_ == 0 ? std::string()
                 : lastSplit_ > 0
                     ? app.tr(", dernière : ", ", last: ") + std::to_string(lastSplit_) +
                           app.tr(" éléments divisés", " elements split")
                     : app.tr(", la dernière n’a rien divisé (seuil ou taille minimale)",
                              ", the last split nothing (threshold or smallest size)")));
        const Mesh& mesh = pipeline_->mesh();
        int finest = 0; // a uniform mesh as fine as the finest element: 4 elements per level
        for (const Element& e : mesh.elements) finest = std::max(finest, e.level);
        o.value(std::to_string(mesh.elements.size()) +
                app.tr(" éléments (uniforme aussi fin : ", " elements (uniform as fine: ") +
                std::to_string(coarseElements_ << (2 * finest)) + app.tr("), ", "), ") +
                std::to_string(mesh.hanging.size()) + app.tr(" sommets en T", " T-vertices"));
        const Solver& solver = pipeline_->solver();
        if (pipeline_->adaptivePassRunning())
            o.value(app.tr("passe en cours : ", "pass running: ") +
                    std::to_string(pipeline_->adaptivePassRowsDone()) + app.tr(" sur ", " of ") +
                    std::to_string(pipeline_->adaptivePassRows()) +
                    app.tr(" nouveaux éléments ont recueilli leur B (Échap : arrêter)",
                           " new elements have gathered their B (Esc: stop)"));
        o.value(app.tr("solution : ", "solution: ") + std::to_string(coarseShots_) +
                app.tr(" tirs", " shots") +
                (regathered_ ? app.tr(" puis ", " then ") + std::to_string(regathered_) +
                                   app.tr(" éléments recueillis (un hémicube chacun), ",
                                          " elements gathered (one hemicube each), ") +
                                   std::to_string(solver.iterations() - coarseShots_) +
                                   app.tr(" tirs de plus", " more shots")
                             : std::string()) +
                app.tr(", énergie non émise ", ", unshot energy ") +
                app.number(100 * solver.measure(), 2) + " %");
        if (stopped_)
            o.note(app.tr("passe arrêtée après ", "pass stopped after ") +
                   std::to_string(stoppedAt_) +
                   app.tr(" éléments : les autres gardent le B de leur parent",
                          " elements: the others keep their parent's B"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<space>", "une passe de subdivision", "one subdivision pass"},
                {"+ -", "seuil plus grand / plus petit", "larger / smaller threshold"},
                {"w", "maillage affiché / caché", "show / hide the mesh"},
                {"c", "critère : radiosité / facteur de forme vers la lumière",
                 "criterion: radiosity / form factor to the light"},
                {"g", "plat / Gouraud", "flat / Gouraud"}};
    }

  private:
    // Each element's form factor to the light, with occlusion, from the light's own hemicube
    // rows by reciprocity: F(e→L) = Σₚ F(p→e) Aₚ / Aₑ over the light's patches p.
    std::vector<Radiosity> formFactorsToLight() const {
        const Mesh& mesh = pipeline_->mesh();
        HemicubeRow rows(mesh);
        std::vector<Radiosity> toLight(mesh.elements.size(), Radiosity(0));
        std::vector<double> row;
        for (const Patch& p : mesh.patches) {
            const Rgb e = mesh.surfaceEmission[size_t(p.surface)];
            if (e.r + e.g + e.b <= 0) continue;
            rows.computeRow(Shooter{p.polygon, 1, p.elements, {}}, row);
            for (size_t j = 0; j < row.size(); ++j)
                toLight[j] += Radiosity(row[j] * p.polygon.area / mesh.elements[j].area);
        }
        return toLight;
    }

    // Continues the running pass for at most `seconds`; shows the new values either way.
    void finishSlice(App& app, double seconds) {
        const size_t rows = pipeline_->adaptivePassRows();
        if (pipeline_->continueAdaptivePass(seconds)) regathered_ += stopped_ ? stoppedAt_ : rows;
        showRadiosity(*renderer_, pipeline_->mesh(), pipeline_->solver().radiosity());
        app.animate(pipeline_->adaptivePassRunning());
    }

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
    size_t lastSplit_ = 0, coarseElements_ = 0, regathered_ = 0, stoppedAt_ = 0;
    int coarseShots_ = 0;
    bool stopped_ = false, formFactorCriterion_ = false;
};

} // namespace

RAD_DEMO_MAIN(SubdivisionDemo)
