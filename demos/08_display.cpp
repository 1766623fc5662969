// Step 8 — display: flat and Gouraud shading, colour bleeding.
//
// In the library: core/mesh/vertex_radiosity.h (vertexRadiosity: the area-weighted vertex
// means), gl/scene_renderer.h (SceneRenderer::draw, Shading::flat and Shading::gouraud).
//
// The Cornell box is solved once, at the start (progressive radiosity with hemicubes, step 9).
// Displaying the solution is an ordinary Z-buffer pass: flat shading gives each element its own
// radiosity, so the mesh shows; Gouraud shading gives each vertex the area-weighted mean of
// the elements around it and interpolates across each element, so the light looks smooth. The
// red and green walls tint the white floor, ceiling and blocks next to them: colour bleeding,
// light that bounced off a coloured surface. Compare with the same box whose walls are grey of
// the same brightness (key b): the tint is gone. The solution does not depend on the viewer:
// walking through the box costs one Z-buffer pass per frame, never a new solution.
//
// Keys: g flat / Gouraud, w wireframe, b coloured / grey walls (colour bleeding),
// ↑ ↓ ← → PgUp PgDn walk through the box; and the shell's keys (h lists them).
#include "core/base/stopwatch.h"
#include "core/display/camera_matrices.h"
#include "core/display/tonemap.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"
#include "shell/common/walk_keys.h"

#include <cstdio>
#include <memory>

namespace {

using namespace rad;

constexpr double patchSize = 110;  // mm: the patches that shoot
constexpr double elementSize = 28; // mm: the elements that receive and are displayed

// The same box with every coloured material replaced by a grey of the same luminance.
Scene greyWalls(Scene scene) {
    for (Material& m : scene.materials) m.rho = Rgb(luminance(m.rho));
    return scene;
}

// Progressive radiosity to 1 % of the emitted power left unshot, run a slice per frame so that
// the window shows the box lighting up with a progress line (at once offscreen).
struct LiveSolve {
    explicit LiveSolve(const Scene& scene)
        : mesh(meshScene(scene, {patchSize, elementSize})), rows(mesh), solver(mesh, rows) {}
    // Shoots for at most `seconds`; true when finished.
    bool run(double seconds) {
        const Stopwatch clock;
        while (!solver.converged() && clock.seconds() < seconds)
            if (solver.shoot() < 0) return true;
        return solver.converged();
    }
    Mesh mesh;
    HemicubeRow rows;
    ProgressiveSolver solver;
};

class DisplayDemo : public Demo {
  public:
    int courseStep() const override { return 8; }
    std::string code() const override {
        return "common/core/mesh/vertex_radiosity.h — vertexRadiosity()";
    }

    void setup(App& app) override {
        mesh_ = meshScene(scene_, {patchSize, elementSize});
        live_ = std::make_unique<LiveSolve>(scene_); // solved in draw(), a slice per frame
        renderer_ = std::make_unique<SceneRenderer>(mesh_);
        if (app.offscreen()) advance(app, 0);
        style_.tonemap.exposure = equilibriumExposure(mesh_);
        style_.wireColour = Rgb(0.15); // dark outlines over the light walls
    }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.1);
        style_.shading = Shading::flat;
        style_.wireframe = false;
        if (grey_ && live_) live_.reset(); // a grey solve under way is given up
        grey_ = false;
        if (!coloured_.empty()) showRadiosity(*renderer_, mesh_, coloured_);
    }

    bool cancel(App& app) override { // Esc: keep the coloured solution as far as it went
        if (!live_) return false;
        if (grey_) {
            grey_ = false;
            showRadiosity(*renderer_, mesh_, coloured_);
        } else {
            coloured_ = live_->solver.radiosity();
        }
        live_.reset();
        app.animate(false);
        return true;
    }

    void step(App& app) override { key(app, 'g'); }

    bool key(App& app, int k) override {
        if (k == 'g') {
            style_.shading = style_.shading == Shading::flat ? Shading::gouraud : Shading::flat;
        } else if (k == 'w') {
            style_.wireframe = !style_.wireframe;
        } else if (k == 'b') {
            if (live_) return true; // a solve is running: b waits for it
            grey_ = !grey_;
            if (grey_ && greySolution_.empty()) // the same mesh, solved with grey walls
                live_ = std::make_unique<LiveSolve>(greyScene_), advance(app, 0);
            else
                showRadiosity(*renderer_, mesh_, grey_ ? greySolution_ : coloured_);
        } else {
            return walkKey(app.camera(), k, 40); // 4 cm a step
        }
        return true;
    }

    Bounds subject(const App&) const override {
        return renderer_->bounds(); // the scene
    }

    void draw(App& app) override {
        if (live_) advance(app, 0.05), frames_ = 0;
        // The display alone, timed to its end (glFinish): what a frame of the walkthrough costs.
        const double start = app.now();
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
        glFinish();
        const double seconds = app.now() - start;
        if (frames_++ == 0) return; // the first frame also compiles the shaders
        frameTime_ = frameTime_ > 0 ? 0.8 * frameTime_ + 0.2 * seconds : seconds;
    }

    void overlay(App& app, Overlay& o) override {
        bool flat = style_.shading == Shading::flat;
        o.formula(flat
                      ? app.tr("plat : chaque élément d’une seule couleur, sa radiosité Bₑ",
                               "flat: each element in one colour, its radiosity Bₑ")
                      : app.tr("Gouraud : B(v) = Σₑ Aₑ Bₑ / Σₑ Aₑ aux sommets v, interpolé",
                               "Gouraud: B(v) = Σₑ Aₑ Bₑ / Σₑ Aₑ at the vertices v, interpolated"));
        o.value(app.count(long(mesh_.elements.size())) + app.tr(" éléments, ", " elements, ") +
                app.count(long(renderer_->triangleCount())) + app.tr(" triangles", " triangles"));
        if (live_)
            o.value(app.tr("calcul de la solution", "computing the solution") +
                    (grey_ ? app.tr(" (murs gris)", " (grey walls)") : "") + " : " +
                    app.count(long(live_->solver.shots())) +
                    app.tr(" tirs, non émis ", " shots, unshot ") +
                    app.number(100 * live_->solver.unshotFraction(), 3) +
                    app.tr(" % (arrêt à 1 %, Échap : arrêter)", " % (stops at 1 %, Esc: stop)"));
        else if (app.offscreen())
            o.value(
                app.tr("affichage : mesuré dans la fenêtre", "display: measured in the window"));
        else if (frameTime_ == 0)
            o.value(
                app.tr("affichage : déplacez-vous pour le mesurer", "display: move to measure it"));
        else
            o.value(app.tr("affichage : ", "display: ") + app.number(1000 * frameTime_, 3) +
                    app.tr(" ms par image (", " ms per frame (") + app.number(1 / frameTime_, 3) +
                    app.tr(" images/s), sans nouvelle solution", " frames/s), no new solution"));
        o.note(grey_ ? app.tr("murs gris de même luminance : sans réflexions colorées",
                              "grey walls of the same luminance: no colour bleeding")
                     : app.tr("murs rouge et vert : ils teintent le sol, le plafond, les blocs",
                              "red and green walls: they tint the floor, ceiling and blocks"));
    }

    std::vector<KeyHelp> keys() const override {
        std::vector<KeyHelp> k{{"g <space>", "plat / Gouraud", "flat / Gouraud"},
                               {"w", "maillage affiché / caché", "show / hide the mesh"},
                               {"b", "murs colorés / gris", "coloured / grey walls"}};
        for (const KeyHelp& w : walkKeyHelp()) k.push_back(w);
        return k;
    }

  private:
    // The solve under way: a slice of `seconds`, then the box shows what it has so far.
    void advance(App& app, double seconds) {
        const bool done = live_->run(app.offscreen() ? 1e300 : seconds);
        showRadiosity(*renderer_, mesh_, live_->solver.radiosity());
        if (done) {
            std::printf("08_display: %d shots, %.2f %% left unshot\n", live_->solver.shots(),
                        100 * live_->solver.unshotFraction());
            (grey_ ? greySolution_ : coloured_) = live_->solver.radiosity();
            live_.reset();
        }
        app.animate(live_ != nullptr);
    }

    Scene scene_ = cornellBox(), greyScene_ = greyWalls(cornellBox());
    Mesh mesh_;
    std::vector<Radiosity> coloured_, greySolution_;
    std::unique_ptr<LiveSolve> live_; // the solve under way, if any
    std::unique_ptr<SceneRenderer> renderer_;
    SceneStyle style_;
    bool grey_ = false;
    double frameTime_ = 0; // seconds, smoothed
    int frames_ = 0;
};

} // namespace

RAD_DEMO_MAIN(DisplayDemo)
