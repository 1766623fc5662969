// Step 4 — a patch projected on the hemicube.
//
// In the library: gl/hemicube_renderer.h (HemicubeRenderer::render draws j into the faces,
// addRow sums its cells); core/formfactors/hemicube.h (Hemicube::addRow, the faces' cameras).
//
// Patch j is projected onto the five faces of the hemicube around dAi (drawn with OpenGL into
// each face: an item buffer); the cells it covers are lit, and the sum of their delta form
// factors is the estimate of F(dAi→Aj). The overlay compares it with the exact value (Lambert).
// A small or distant patch covers few cells: moving it by a fraction of a cell, or changing the
// resolution R, makes the estimate jump (aliasing). The plot shows the error against R.
//
// Keys: ← → ↑ ↓ move j, a / z tilt j, + / - resolution R, u fold / unfold the hemicube,
// space a sub-cell step of j; and the shell's keys (h lists them).
#include "core/formfactors/lambert.h"
#include "core/geometry/polygon_shapes.h"
#include "gl/hemicube_renderer.h"
#include "gl/hemicube_view.h"
#include "gl/plot.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace rad;

const Rgba jColour{0.98f, 0.62f, 0.22f}, white{1, 1, 1};

class HemicubeProjectionDemo : public Demo {
  public:
    int courseStep() const override { return 4; }
    std::string code() const override {
        return "common/gl/hemicube_renderer.h — HemicubeRenderer::render()";
    }

    void reset(App& app) override {
        centre_ = {0.45, 1.3, -0.33};
        tilt_ = 0;
        resolution_ = 16;
        unfolded_ = false;
        app.camera() = Camera{{3.0, 2.9, 3.6}, {-1.2, 0.55, 0.4}, {0, 1, 0}, 40};
        update();
    }

    void step(App&) override {
        centre_.x +=
            0.02; // a fraction of a cell: the estimate jumps while the exact value barely moves
        update();
    }

    bool key(App& app, int k) override {
        bool changed = true;
        if (k == key::left || k == key::right)
            centre_.x += k == key::right ? 0.1 : -0.1;
        else if (k == key::up || k == key::down)
            centre_.z += k == key::down ? 0.1 : -0.1;
        else if (k == 'a' || k == 'z')
            tilt_ += k == 'a' ? 10 : -10;
        else if (k == '+' || k == '-')
            changed = setBounded(resolution_, k == '+' ? resolution_ * 2 : resolution_ / 2, 2, 256);
        else if (k == 'u')
            unfolded_ = !unfolded_;
        else
            return false;
        if (changed) recompute(app);
        return true;
    }

    // After a key: from R = 128 up (a second or two at 256) the shell shows the picture with a
    // progress line first
    void recompute(App& app) {
        if (resolution_ < 128) return update();
        app.work(app.tr("calcul en cours… hémicube R = ", "computing… hemicube R = ") +
                     std::to_string(resolution_),
                 [this] { update(); });
    }

    Bounds subject(const App&) const override {
        Bounds box{{-1, 0, -1}, {1, 1, 1}}; // the hemicube, then j
        for (const point3& v : j_.vertices) box.add(v);
        return box;
    }

    void panels(App&, std::vector<PanelRequest>& p) override { p.push_back({"plot", 560, 380}); }

    void draw(App& app) override {
        Painter& paint = app.painter();
        paint.begin3D(app.clipFromWorld(Bounds{{-2, 0, -2}, {2, 2, 2}}), app.width(), app.height());
        // The cells: lit where the item buffer holds j (id 1), dim elsewhere.
        const Hemicube& cube = renderer_->hemicube();
        const auto& items = renderer_->items();
        HemicubeView view;
        view.unfolded = unfolded_;
        drawHemicubeCells(paint, cube, frame_, view, [&](HemicubeFace f, int i, int j) {
            bool covered = items[cube.cellIndex(f, i, j)] == 1;
            return covered ? jColour : Rgba(0.3f, 0.35f, 0.45f, 0.9f);
        });
        paint.polygon(j_.vertices, jColour.withAlpha(0.85f));
        paint.flush();
        paint.outline(j_.vertices, white, 2);
        paint.flush();
        // dAi and its rays to j's corners, seen through the folded cube's faces (inside it they
        // would be hidden): where a ray crosses a face is where j's corner lands.
        for (const point3& v : j_.vertices)
            paint.line(frame_.origin, v, white.withAlpha(0.5f), 1.5);
        paint.point(frame_.origin, white, 10);
        paint.flush({false, false});
        app.label(j_.vertices[2] + vec3(0.1, 0.08, 0), "j", white, 44);
        app.label(frame_.origin + frame_.u * 0.35 - frame_.v * 0.35, "dAᵢ", white, 32);
        // The error against R, on log axes.
        const PlacedPanel at = app.panel("plot");
        paint.begin2D(app.width(), app.height());
        Plot plot{.title = app.tr("erreur relative selon R", "relative error against R"),
                  .xLabel = "R",
                  .yLabel = "",
                  .logX = true,
                  .logY = true,
                  .integerX = true, // R counts cells along an edge
                  .series = {},
                  .marks = {}};
        plot.series.push_back({errors_, Rgba(0.5f, 0.8f, 1.0f), app.tr("hémicube", "hemicube")});
        for (const vec2& e : errors_)
            if (int(e.x) == resolution_) plot.marks.push_back(e);
        PlotFrame frame{at.rect.x, at.rect.y, at.rect.w, at.rect.h, 26 * at.scale};
        drawPlot(paint, app.text(), plot, frame, [&](double v) { return app.number(v, 2); });
        paint.flush({false, false});
    }

    void overlay(App& app, Overlay& o) override {
        o.formula(app.tr("F(dAᵢ→Aⱼ) ≈ Σ ΔF des cellules couvertes par j",
                         "F(dAᵢ→Aⱼ) ≈ Σ ΔF over the cells j covers"));
        o.value(app.tr("R = ", "R = ") + std::to_string(resolution_) +
                app.tr("   cellules couvertes : ", "   cells covered: ") +
                std::to_string(covered_));
        o.value(app.tr("hémicube : ", "hemicube: ") + app.number(estimate_, 5) +
                app.tr("    exact (Lambert) : ", "    exact (Lambert): ") + app.number(exact_, 5));
        if (exact_ > 0)
            o.value(app.tr("erreur : ", "error: ") +
                    app.number(100 * (estimate_ - exact_) / exact_, 3) + " %");
        else // tilted past 90°: dAi sees j's back (or nothing of it), which sends nothing to it
            o.value(app.tr("F = 0 : dAᵢ ne voit que le dos de j (ou rien), qui ne lui envoie rien",
                           "F = 0: dAᵢ sees only j's back (or nothing of it), which sends it "
                           "nothing"));
        o.note(app.tr("espace : décaler j d’une fraction de cellule (crénelage)",
                      "space: shift j by a fraction of a cell (aliasing)"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<left> <right> <up> <down>", "déplacer j", "move j"},
                {"a z", "incliner j", "tilt j"},
                {"+ -", "résolution R", "resolution R"},
                {"u", "déplier / replier l’hémicube", "unfold / fold the hemicube"},
                {"<space>", "décaler j d’une fraction de cellule (crénelage)",
                 "shift j by a fraction of a cell (aliasing)"}};
    }

  private:
    // F(dAi -> j) by a hemicube of resolution R drawn with j alone.
    double estimate(int R, std::unique_ptr<HemicubeRenderer>* keep = nullptr) {
        HemicubeSettings settings;
        settings.resolution = R;
        // Receivers: j (id 1) and the floor i lies on (id 2, edge-on to dAi: it covers no cell, but
        // it keeps the point inside the scene's bounds, which set the renderer's depth range).
        auto renderer =
            std::make_unique<HemicubeRenderer>(std::vector<Polygon>{j_, floor_}, settings);
        renderer->render(frame_.origin, frame_.n);
        std::vector<double> row(1, 0.0);
        renderer->addRow(1.0, row);
        if (keep) *keep = std::move(renderer);
        return row[0];
    }

    void update() {
        frame_ = tangentFrame({0, 0, 0}, {0, 1, 0});
        floor_ = makeSquare({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 2.5);
        double t = tilt_ * pi / 180;
        j_ = makeSquare(centre_, {1, 0, 0}, {0, std::sin(t), std::cos(t)},
                        0.5); // small: aliasing shows
        exact_ = pointToPolygon(frame_.origin, frame_.n, j_.vertices);
        estimate_ = estimate(resolution_, &renderer_);
        covered_ = int(std::count(renderer_->items().begin(), renderer_->items().end(), 1u));
        errors_.clear();
        if (exact_ > 0) // a relative error: none against F = 0
            for (int R = 2; R <= 256; R *= 2)
                errors_.push_back({double(R), std::abs(estimate(R) - exact_) / exact_});
    }

    point3 centre_{0, 1, 0};
    double tilt_ = 0, exact_ = 0, estimate_ = 0;
    int resolution_ = 16, covered_ = 0;
    bool unfolded_ = false;
    TangentFrame frame_;
    Polygon j_, floor_;
    std::unique_ptr<HemicubeRenderer> renderer_;
    std::vector<vec2> errors_;
};

} // namespace

RAD_DEMO_MAIN(HemicubeProjectionDemo)
