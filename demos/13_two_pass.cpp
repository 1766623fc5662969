// Step 13 — the two-pass method: radiosity first, then ray tracing for what radiosity cannot do.
// In the library: core/render/two_pass.h, core/render/two_pass_picture.h (the picture filled in
// between frames, the clicked pixel's ray tree), core/solvers/progressive.h, gl/image_quad.h.
//
// A Cornell box with a mirror sphere and a glass sphere. The first pass solves the diffuse light
// once, for every viewer; the spheres are black occluders to it. The second pass traces the view:
// an eye ray meeting a diffuse surface reads the solution's B/π there; at the mirror it is
// reflected, at the glass it splits into reflected and refracted rays (Fresnel), to a depth
// limit. The picture fills in row by row over the radiosity-only view. A click draws a pixel's
// ray tree: eye ray (white), reflections (yellow), refractions (cyan), a dot where B/π was read.
// Still missing from the course's method: diffuse light after a specular bounce (the glass's
// caustic on the floor). The fourth view solves the first pass again with extended form factors
// (core/render/specular_paths.h: rays that continue at mirrors and glass), which bring it in.
//
// Keys: t two-pass / split / radiosity only / two-pass with specular paths, click a pixel's ray
// tree; and the shell's keys.
#include "core/base/stopwatch.h"
#include "core/display/equilibrium_exposure.h"
#include "core/display/tonemap.h"
#include "core/render/specular_paths.h"
#include "core/render/two_pass.h"
#include "core/render/two_pass_picture.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "gl/image_quad.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <memory>

namespace {

using namespace rad;

constexpr double patchSize = 110;  // mm: the patches that shoot
constexpr double elementSize = 28; // mm: the elements that receive and are displayed

struct LiveSolve { // progressive radiosity to 1 % unshot, a slice per frame (as step 8)
    LiveSolve(const Mesh& m, std::unique_ptr<FormFactorRow> r)
        : rows(std::move(r)), solver(m, *rows) {}
    bool run(double seconds) {
        const Stopwatch clock;
        while (!solver.converged() && clock.seconds() < seconds)
            if (solver.shoot() < 0) return true;
        return solver.converged();
    }
    std::unique_ptr<FormFactorRow> rows;
    ProgressiveSolver solver;
};

class TwoPassDemo : public Demo {
  public:
    int courseStep() const override { return 13; }
    std::string code() const override {
        return "common/core/render/two_pass.h — TwoPassRenderer::render()";
    }

    void setup(App& app) override {
        mesh_ = meshScene(scene_, {patchSize, elementSize});
        renderer_ = std::make_unique<SceneRenderer>(mesh_);
        live_ = std::make_unique<LiveSolve>(mesh_, std::make_unique<HemicubeRow>(mesh_));
        quad_ = std::make_unique<ImageQuad>();
        if (app.offscreen()) solve(app, 1e300);
    }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        mode_ = twoPass;
        style_.shading = Shading::gouraud;
        // The first ray tree: the pixel that sees the glass sphere a little above its centre
        pick(app.camera().eye, point3(170, 130, 170) - app.camera().eye);
        clicked_ = false;
    }

    bool cancel(App&) override { // Esc: keep the solution as far as it went
        if (!live_) return false;
        finish();
        return true;
    }

    bool key(App& app, int k) override {
        if (k != 't') return false;
        mode_ = Mode((mode_ + 1) % 4);
        if (mode_ == specularPaths && !extended_ && !live_) { // its first pass, once
            live_ = std::make_unique<LiveSolve>(
                mesh_, std::make_unique<SpecularPathRow>(scene_, mesh_,
                                                         std::make_unique<HemicubeRow>(mesh_)));
            if (app.offscreen()) solve(app, 1e300);
        }
        showRadiosity(*renderer_, mesh_, shownRadiosity());
        return true;
    }

    bool click(App& app, int x, int y) override {
        const App::PixelRay ray = app.rayThrough(x, y, renderer_->bounds());
        clicked_ = true;
        return pick(app.camera().eye, ray.farPoint - app.camera().eye);
    }

    Bounds subject(const App&) const override { return renderer_->bounds(); }

    void draw(App& app) override {
        if (live_) solve(app, 0.05);
        const glm::dmat4 clip = app.clipFromWorld(renderer_->bounds());
        renderer_->draw(clip, style_);
        if (!current()) return;
        const Camera& c = app.camera();
        // The camera's image lands on the screen where the layout framed it: its corners
        Painter& paint = app.painter();
        paint.begin3D(clip, app.width(), app.height());
        vec2 lo, hi;
        const int w = picture_.options().width, h = picture_.options().height,
                  rows = picture_.rows();
        auto corner = [&](double px, double py, vec2& at) {
            return paint.toPixels(c.eye + TwoPassRenderer::pixelDirection(c, w, h, px, py), at);
        };
        if (mode_ != radiosityOnly && rows > 0 && corner(0, 0, lo) && corner(w, h, hi)) {
            const int x0 = mode_ == split ? w / 2 : 0;
            Image8 part(w - x0, rows);
            for (int y = 0; y < rows; ++y)
                std::copy_n(picture_.bytes().at(x0, y), 4 * part.width, part.at(0, y));
            float clear[4]; // where the rays met nothing: the window's background
            glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
            for (size_t i = 0; i < part.rgba.size(); i += 4)
                if (part.rgba[i + 3] == 0)
                    for (int band = 0; band < 4; ++band)
                        part.rgba[i + size_t(band)] = std::uint8_t(255 * clear[band] + 0.5f);
            const double sx = (hi.x - lo.x) / w, sy = (hi.y - lo.y) / h;
            quad_->set(part);
            quad_->draw(lo.x + sx * x0, lo.y, sx * part.width, sy * rows, app.width(),
                        app.height());
        }
        // The ray tree of the chosen pixel, over everything
        const Rgba colours[3] = {{1, 1, 1}, {1, 0.85f, 0.2f}, {0.3f, 0.9f, 1}};
        for (const RaySegment& s : tree_.segments) {
            paint.line(s.from, s.to, colours[s.kind].withAlpha(float(0.4 + 0.6 * s.weight)), 2.5);
            if (s.diffuse) paint.point(s.to, Rgba(1, 0.45f, 0.1f), 12);
        }
        paint.flush({false, false});
        if (tree_.firstDiffuse >= 0) // the first place the solution was read
            app.label(tree_.segments[size_t(tree_.firstDiffuse)].to,
                      app.tr("B/π lu ici", "B/π read here"), Rgba(1, 0.6f, 0.3f), 26, 14);
    }

    void overlay(App& app, Overlay& o) override {
        update(app); // before the text, so that it shows this frame's rows
        o.formula(app.tr("L = B/π (1re passe) + Kₛ L(réfléchi) + (1−F) L(réfracté) (2e passe)",
                         "L = B/π (pass 1) + Kₛ L(reflected) + (1−F) L(refracted) (pass 2)"));
        const char* shown[4][2] = {
            {"deux passes", "two-pass"},
            {"gauche radiosité, droite deux passes", "left radiosity, right two-pass"},
            {"radiosité seule", "radiosity only"},
            {"deux passes + chemins spéculaires", "two-pass + specular paths"}};
        std::string line = app.tr("vue : ", "view: ") + app.tr(shown[mode_][0], shown[mode_][1]);
        if (live_)
            line += app.tr(" — 1re passe : ", " — pass 1: ") +
                    app.count(long(live_->solver.shots())) +
                    app.tr(" tirs, non émis ", " shots, unshot ") +
                    app.number(100 * live_->solver.unshotFraction(), 3) + " %";
        else if (!picture_.done())
            line += app.tr(" — 2e passe : ligne ", " — pass 2: row ") +
                    std::to_string(picture_.rows()) + " / " +
                    std::to_string(picture_.options().height);
        else
            line += app.tr(" — 2e passe : ", " — pass 2: ") + app.number(picture_.rays(), 3) +
                    app.tr(" rayons", " rays");
        o.value(line);
        if (mode_ == specularPaths)
            o.note(app.tr("1re passe : facteurs de forme étendus (rayons qui continuent aux "
                          "miroirs et au verre) : la caustique, la lumière du miroir au plafond",
                          "pass 1: extended form factors (rays that continue at mirrors and "
                          "glass): the caustic, the mirror's light on the ceiling"));
        else
            o.note(app.tr("manque encore : la caustique du verre sur le sol, la lumière du miroir "
                          "au plafond (lumière diffuse après un rebond spéculaire)",
                          "still missing: the glass's caustic on the floor, the mirror's light on "
                          "the ceiling (diffuse light after a specular bounce)"));
        treeNote(app, o);
    }

    // A word on the clicked pixel's ray tree where the drawing alone would puzzle (its cases:
    // core/render/two_pass_picture.h).
    void treeNote(App& app, Overlay& o) const {
        if (!clicked_) return;
        if (tree_.note == PixelRayTree::backOut)
            o.note(app.tr("rayon choisi : un reflet le renvoie vers la caméra ; il sort par "
                          "l’ouverture de la boîte sans rien rencontrer (trait coupé au bord)",
                          "chosen ray: a reflection sends it back towards the camera; it leaves "
                          "through the box's opening and meets nothing (the stroke is cut at the "
                          "edge)"));
        else if (tree_.note == PixelRayTree::escaped)
            o.note(app.tr("rayon choisi : une branche sort de la boîte, ne rencontre rien et "
                          "n’apporte rien",
                          "chosen ray: a branch leaves the box, meets nothing and adds nothing"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"t", "deux passes / partagé / radiosité seule / + chemins spéculaires",
                 "two-pass / split / radiosity only / + specular paths"},
                {"<click>", "l’arbre de rayons d’un pixel", "a pixel's ray tree"}};
    }

  private:
    enum Mode { twoPass, split, radiosityOnly, specularPaths };

    // The second pass of the view shown: over the course's first pass, or (the fourth view) over
    // the one with specular paths; null while that is being solved.
    const TwoPassRenderer* current() const {
        return mode_ == specularPaths ? extended_.get() : tracer_.get();
    }
    const std::vector<Radiosity>& shownRadiosity() const {
        if (live_) return live_->solver.radiosity();
        return mode_ == specularPaths && extended_ ? Bextended_ : B_;
    }

    void solve(App& app, double seconds) {
        showRadiosity(*renderer_, mesh_, live_->solver.radiosity()); // as far as it went
        if (live_->run(seconds)) finish();
        app.animate(true); // and the second pass follows
    }

    void finish() {
        const bool first = !tracer_;
        (first ? B_ : Bextended_) = live_->solver.radiosity();
        live_.reset();
        if (first) {
            style_.tonemap.exposure = equilibriumExposure(mesh_, 0.45); // every view
            tracer_ = std::make_unique<TwoPassRenderer>(scene_, mesh_, B_);
        } else {
            extended_ = std::make_unique<TwoPassRenderer>(scene_, mesh_, Bextended_);
        }
        showRadiosity(*renderer_, mesh_, shownRadiosity());
        if (!tree_.segments.empty())
            pick(tree_.segments[0].from, tree_.segments[0].to - tree_.segments[0].from);
    }

    // This frame's rows of the picture (all of them offscreen), started again when the camera,
    // the window or the view's first pass changed
    void update(App& app) {
        if (!current()) return;
        picture_.follow(current(), app.camera(), app.width(), app.height());
        picture_.trace(app.offscreen() ? 1e300 : 0.06, Tonemap{style_.tonemap.exposure});
        app.animate(!picture_.done());
    }

    bool pick(const point3& eye, const vec3& d) {
        tree_ = pixelRayTree(current(), eye, d, picture_.options());
        return true;
    }

    Scene scene_ = cornellSpecular();
    Mesh mesh_;
    std::vector<Radiosity> B_, Bextended_; // the course's first pass; with specular paths
    std::unique_ptr<LiveSolve> live_;      // the first pass under way, if any
    std::unique_ptr<SceneRenderer> renderer_;
    std::unique_ptr<TwoPassRenderer> tracer_, extended_; // over B_, over Bextended_
    std::unique_ptr<ImageQuad> quad_;
    SceneStyle style_;
    TwoPassPicture picture_; // the second pass of the view shown, filled in between frames
    PixelRayTree tree_;
    bool clicked_ = false; // tree_ is a pixel the user clicked (not the opening's example)
    Mode mode_ = twoPass;
};

} // namespace

RAD_DEMO_MAIN(TwoPassDemo)
