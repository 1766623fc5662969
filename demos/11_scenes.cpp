// Examples and conclusion — large scenes.
//
// In the library: core/scene/large_scenes.h (cathedral, factory), core/solvers/pipeline.h
// (SolvePipeline::solveFor: shots between frames), core/display/display_lod.h (DisplayLod::select:
// the blocks), gl/large_scene_renderer.h (LargeSceneRenderer).
//
// The course's examples: a cathedral (a nave with aisles, columns, its windows as area lights)
// and a factory (sawtooth roofs with skylights, machines, lamps), each meshed into thousands of
// elements. No matrix could be stored for them comfortably, so progressive radiosity solves
// them live: between two frames the window shoots as many patches as it can (the brightest
// first), and the picture improves as it shoots: the windows and skylights first light the
// floor, then the light bounces into the aisles and under the roofs. Soft shadows and indirect
// light come for free; view independence too: walk through while it solves. Its drawbacks are
// visible as well: diffuse light only, and slowness (count the shots per second).
//
// Walking through stays cheap however many elements there are: the back of every surface is
// left out (a closed interior never shows it), and the elements far down the nave that cover a
// pixel or less are drawn in blocks, each with the mean of its elements (display_lod.h). The
// overlay counts the triangles drawn, the mesh overlay (w) outlines what is drawn (elements near,
// blocks far), and d switches to drawing every element.
//
// A scene of your own (OBJ + MTL, core/scene/obj_loader.h) opens the same way: in the web page,
// dropped on it or picked with its button (Demo::open); a file the loader refuses leaves the
// step as it was and shows the loader's message.
//
// Keys: space pause / resume the shooting, + a hundred shots now (none once converged),
// c cathedral / factory, a ambient term, w mesh overlay, d level of detail, ↑ ↓ ← → PgUp PgDn
// walk; and the shell's keys (h lists them).
#include "core/scene/large_scenes.h"
#include "core/scene/obj_loader.h"
#include "core/solvers/pipeline.h"
#include "gl/hemicube_renderer.h"
#include "gl/large_scene_renderer.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"
#include "shell/common/walk_keys.h"

#include <filesystem>
#include <memory>

namespace {

using namespace rad;

struct Example {
    const char* scene;     // its built-in name (core/scene/large_scenes.h)
    const char *fr, *en;   // what it is called in the overlay
    double patch, element; // metres: patches shoot, elements receive
};
const Example examples[2] = {{"cathedral:6", "cathédrale", "cathedral", 2, 1},
                             {"factory:4", "usine", "factory", 2, 1}};
constexpr double frameBudget = 0.03; // seconds of shooting between two frames
constexpr double lodPixels = 2;      // merge blocks of elements at most this many pixels a side

class ScenesDemo : public Demo {
  public:
    int courseStep() const override { return 11; }
    std::string code() const override {
        return "common/core/solvers/pipeline.h — SolvePipeline::solveFor()";
    }

    void reset(App& app) override {
        load(app, 0);
        running_ = true;
        ambient_ = true;
        style_.wireframe = false;
        style_.cullBackFaces = true;
        style_.lodPixels = lodPixels;
    }

    void step(App&) override { running_ = !running_; }

    bool key(App& app, int k) override {
        if (k == '+') {
            // A hundred shots, fewer when the solve converges first: at convergence, nothing
            if (!shootUntilConverged(100)) return true;
        } else if (k == 'c')
            load(app, example_ == 0 ? 1 : 0);
        else if (k == 'a')
            ambient_ = !ambient_;
        else if (k == 'w')
            style_.wireframe = !style_.wireframe;
        else if (k == 'd')
            style_.lodPixels = style_.lodPixels > 0 ? 0 : lodPixels;
        else
            return walkKey(app.camera(), k, 1.0); // a metre a step
        shown_ = false;
        return true;
    }

    Bounds subject(const App&) const override {
        return renderer_->bounds(); // the scene
    }

    void draw(App& app) override {
        // Shoot between frames (the window only: an offscreen image is one frame after its keys).
        const bool live = running_ && !app.offscreen() && !pipeline_->solver().converged();
        int shots = 0;
        if (live) {
            shots = pipeline_->solveFor(frameBudget);
            shown_ = false;
        }
        // Shots and frames per second of the wall clock, smoothed over about ten frames.
        const double t = app.now(), dt = t - lastFrame_;
        if (lastFrame_ > 0 && dt > 0) {
            shotsPerSecond_ = 0.9 * shotsPerSecond_ + 0.1 * shots / dt;
            framesPerSecond_ = 0.9 * framesPerSecond_ + 0.1 / dt;
        }
        lastFrame_ = t;
        app.animate(live);
        const Solver& solver = pipeline_->solver();
        if (!shown_)
            showRadiosity(*renderer_, pipeline_->mesh(),
                          ambient_ ? solver.displayRadiosity() : solver.radiosity());
        shown_ = true;
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
    }

    void values(const App&, std::vector<std::pair<std::string, double>>& v) const override {
        v.push_back({"user_scene", example_ < 0 ? 1 : 0});
        v.push_back({"patches", double(pipeline_->mesh().patches.size())});
        v.push_back({"elements", double(pipeline_->mesh().elements.size())});
    }

    void overlay(App& app, Overlay& o) override {
        const Mesh& mesh = pipeline_->mesh();
        const Solver& solver = pipeline_->solver();
        const std::string name = example_ < 0
                                     ? userScene_
                                     : app.tr(examples[example_].fr, examples[example_].en) + " (" +
                                           app.surfaceName(examples[example_].scene) + ")";
        o.value(name + app.tr(" : ", ": ") + app.count(long(mesh.patches.size())) +
                app.tr(" patchs, ", " patches, ") + app.count(long(mesh.elements.size())) +
                app.tr(" éléments", " elements"));
        std::string state =
            solver.converged() ? app.tr("  convergé", "  converged")
            : app.offscreen()  ? app.tr("  (hors écran : + tire)", "  (offscreen: + shoots)")
            : !running_
                ? app.tr("  en pause", "  paused")
                : "  " + app.number(shotsPerSecond_, 3) + app.tr(" tirs/s, ", " shots/s, ") +
                      app.number(framesPerSecond_, 3) + app.tr(" images/s", " frames/s");
        o.value(app.tr("tirs : ", "shots: ") + std::to_string(solver.iterations()) +
                app.tr(", énergie non émise ", ", unshot energy ") +
                app.number(100 * solver.measure(), 3) + " %" + state);
        // What each part of the display leaves out, counted separately: back faces and what is
        // out of view, then the blocks of the level of detail (none where every element spans
        // more than lodPixels, as in a small example at a small size).
        const auto& last = renderer_->lastDraw();
        const std::string drawn = std::to_string(last.triangles),
                          all = std::to_string(renderer_->triangleCount());
        if (style_.lodPixels > 0) {
            o.note(app.tr("triangles dessinés : " + drawn + " sur " + all +
                              " ; laissés de côté (dos, hors champ) : " +
                              std::to_string(last.culledElements) + " éléments",
                          "triangles drawn: " + drawn + " of " + all +
                              "; left out (back faces, out of view): " +
                              std::to_string(last.culledElements) + " elements"));
            o.note(app.tr("niveau de détail : " + std::to_string(last.mergedElements) +
                              " éléments fondus en " + std::to_string(last.coarseBlocks) +
                              " blocs (d : tous les éléments)",
                          "level of detail: " + std::to_string(last.mergedElements) +
                              " elements merged into " + std::to_string(last.coarseBlocks) +
                              " blocks (d: every element)"));
        } else {
            o.note(app.tr("niveau de détail coupé : les " + all +
                              " triangles envoyés (d : le remettre)",
                          "level of detail off: all " + all + " triangles sent (d: turn it on)"));
        }
        o.note(ambient_ ? app.tr("avec le terme ambiant (a : sans)",
                                 "with the ambient term (a: without)")
                        : app.tr("sans terme ambiant (a : avec)", "no ambient term (a: with it)"));
        o.note(
            app.tr("lumière diffuse seulement : pas de reflets ni de transparence ; souvent, une "
                   "passe de lancer de rayons les ajoute ensuite",
                   "diffuse light only: no highlights, no transparency; often a ray-traced pass "
                   "adds them afterwards"));
    }

    std::vector<KeyHelp> keys() const override {
        std::vector<KeyHelp> k{
            {"<space>", "tirs en pause / en cours", "pause / resume the shooting"},
            {"+", "cent tirs tout de suite (jusqu’à la convergence)",
             "a hundred shots now (up to convergence)"},
            {"c", "cathédrale / usine", "cathedral / factory"},
            {"a", "terme ambiant", "ambient term"},
            {"w", "maillage affiché / caché", "show / hide the mesh"},
            {"d", "niveau de détail / tous les éléments", "level of detail / every element"}};
        for (const KeyHelp& w : walkKeyHelp()) k.push_back(w);
        return k;
    }

    // A scene of the user's (the web page's drop zone or file picker), read by the suite's OBJ
    // loader, meshed as `radiosity solve` meshes it by default (patches 1/8 of its diagonal,
    // elements 1/40). A bad file throws the loader's message and leaves the step as it was.
    bool open(App& app, const std::string& path) override {
        const Scene scene = loadObj(path);
        const double diagonal = scene.bounds().diagonal();
        start(app, scene, diagonal / 8, diagonal / 40);
        example_ = -1;
        userScene_ = std::filesystem::path(path).filename().string();
        running_ = true;
        return true;
    }

  private:
    // Up to `shots` shots, stopping at convergence; false when none was left to do.
    bool shootUntilConverged(int shots) {
        int done = 0;
        while (done < shots && !pipeline_->solver().converged() && pipeline_->step(1) == 1) ++done;
        return done > 0;
    }

    void load(App& app, int example) {
        example_ = example;
        const Example& ex = examples[example];
        start(app, *largeSceneArgument(ex.scene), ex.patch, ex.element);
    }

    void start(App& app, const Scene& scene, double patch, double element) {
        pipeline_.reset(), renderer_.reset();
        // Progressive radiosity, started but not solved: it shoots between frames
        PipelineOptions options;
        options.mesh = {patch, element};
        options.progressive.stopFraction = 0.001;
        pipeline_ = std::make_unique<SolvePipeline>(
            scene, options, [](const Mesh& m) { return std::make_unique<HemicubeRow>(m); });
        pipeline_->start();
        renderer_ = std::make_unique<LargeSceneRenderer>(pipeline_->mesh());
        style_.tonemap.exposure = equilibriumExposure(pipeline_->mesh());
        style_.wireColour = Rgb(0.2);
        app.camera() = scene.viewCamera();
        shotsPerSecond_ = framesPerSecond_ = lastFrame_ = 0;
        shown_ = false;
    }

    int example_ = 0;       // examples[example_], or -1: the user's scene, userScene_
    std::string userScene_; // its file's name
    std::unique_ptr<SolvePipeline> pipeline_;
    std::unique_ptr<LargeSceneRenderer> renderer_;
    LargeSceneStyle style_;
    bool running_ = true, ambient_ = true, shown_ = false;
    double shotsPerSecond_ = 0, framesPerSecond_ = 0, lastFrame_ = 0;
};

} // namespace

RAD_DEMO_MAIN(ScenesDemo)
