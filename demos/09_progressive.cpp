// Step 9 — progressive radiosity.
//
// In the library: core/solvers/progressive.h (ProgressiveSolver::shoot: one shot;
// nextShooter, ambient, displayRadiosity).
//
// No matrix: one row of form factors at a time, computed when it is used. Two arrays, B (the
// radiosity so far) and ΔB (received but not yet shot), both start at E; the bars at the bottom
// show both per patch ((B − E)·A, ΔB·A). Each `space` is one shot: the patch p with the most
// ΔB·A (pink) computes its row Fₚⱼ with one hemicube (then yellow, its hemicube drawn at its
// centre; top right, what its cells see) and gives every element j its share
//     ΔR = ρⱼ ΔBₚ Fₚⱼ Aₚ / Aⱼ ;   ΔBⱼ += ΔR ;   Bⱼ += ΔR ;   then ΔBₚ = 0.
// The first shots light the box directly, the next ones bounce the light. The ambient term
// (key a) spreads the energy not yet shot evenly over the room, for display only, so the early
// pictures are not too dark. The plot shows the unshot fraction against the shots; key o
// restarts in sequential order (patches in turn), slower, its curve kept beside the other. A
// patch that receives after shooting shoots again: the overlay counts those repeat shots.
//
// Keys: space one shot, t ten shots, a ambient term, o largest-first / sequential order;
// and the shell's keys (h lists them).
#include "core/display/camera_matrices.h"
#include "core/display/tonemap.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "gl/image_quad.h"
#include "gl/plot.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <memory>

namespace {

using namespace rad;

constexpr double patchSize = 110;  // mm: the patches that shoot
constexpr double elementSize = 55; // mm: the elements that receive and are displayed
constexpr int hemicubeResolution = 64;
const Rgba pink(1, 0.35f, 0.75f); // the next shooter

class ProgressiveDemo : public Demo {
  public:
    int courseStep() const override { return 9; }
    std::string code() const override {
        return "common/core/solvers/progressive.h — ProgressiveSolver::shoot()";
    }

    void setup(App&) override {
        mesh_ = meshScene(scene_, {patchSize, elementSize});
        HemicubeSettings settings;
        settings.resolution = hemicubeResolution;
        hemicubes_ = std::make_unique<HemicubeRenderer>(mesh_, settings);
        rows_ = std::make_unique<HemicubeRow>(*hemicubes_);
        renderer_ = std::make_unique<SceneRenderer>(mesh_);
        style_.tonemap.exposure = equilibriumExposure(mesh_);
        items_ = std::make_unique<ImageQuad>();
    }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.25); // room around the box for the inset, the bars and the plot
        ambient_ = false;
        order_ = ShootingOrder::LargestUnshot;
        other_.clear();
        restart();
    }

    void step(App&) override { shoot(1); }

    bool key(App&, int k) override {
        if (k == 't')
            shoot(10);
        else if (k == 'a')
            ambient_ = !ambient_;
        else if (k == 'o') {
            other_ = curve(); // keep this order's curve to compare
            order_ = order_ == ShootingOrder::LargestUnshot ? ShootingOrder::Sequential
                                                            : ShootingOrder::LargestUnshot;
            restart();
        } else
            return false;
        return true;
    }

    Bounds subject(const App&) const override { return renderer_->bounds(); } // the box
    void panels(App&, std::vector<PanelRequest>& p) override { // inset: the hemicube, caption
        if (shooter_ >= 0) p.push_back({"inset", 330, 380});
        p.insert(p.end(), {{"bars", 760, 190}, {"plot", 560, 340}});
    }

    void draw(App& app) override {
        showRadiosity(*renderer_, mesh_,
                      ambient_ ? solver_->displayRadiosity() : solver_->radiosity());
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
        Painter& paint = app.painter();
        const Rgba yellow(1, 0.85f, 0.2f);
        paint.begin3D(app.clipFromWorld(renderer_->bounds()), app.width(), app.height());
        if (int next = solver_->nextShooter(); next >= 0) // the next shooter
            paint.outline(mesh_.patches[size_t(next)].polygon.vertices, pink, 3);
        if (shooter_ >= 0) { // the last shooter, and its hemicube (the unit cube scaled to 40 mm)
            const Polygon& patch = mesh_.patches[size_t(shooter_)].polygon;
            paint.outline(patch.vertices, yellow, 4);
            const TangentFrame& f = hemicubes_->lastFrame();
            auto at = [&](double x, double y, double z) {
                return f.origin + 40.0 * (x * f.u + y * f.v + z * f.n);
            };
            for (int k = 0; k < 4; ++k) {
                const double cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
                int m = (k + 1) % 4;
                paint.line(at(cx[k], cy[k], 1), at(cx[m], cy[m], 1), yellow, 2); // top face
                paint.line(at(cx[k], cy[k], 0), at(cx[m], cy[m], 0), yellow, 2); // base
                paint.line(at(cx[k], cy[k], 0), at(cx[k], cy[k], 1), yellow, 2); // side edge
            }
        }
        paint.flush({false, false});
        const PlacedPanel at = app.panel("inset");
        const double s = at.scale, side = 330 * s, x = at.rect.x, y = at.rect.y;
        if (shooter_ >= 0 && at.shown()) { // what the shooter's hemicube saw, the unfolded cross
            items_->draw(x, y, side, side, app.width(), app.height());
        }
        paint.begin2D(app.width(), app.height());
        if (shooter_ >= 0 && at.shown()) {
            paint.frame(x, y, side, side, yellow, 2 * s);
            app.text().add(app.tr("l’hémicube de l’émetteur", "the shooter’s hemicube"), x,
                           y + side + 32 * s, 24 * s, Rgba(0.9f, 0.9f, 0.9f));
        }
        const PlacedPanel bars = app.panel("bars");
        if (bars.shown())
            drawBars(app, bars.rect.x, bars.rect.y, bars.rect.w, bars.rect.h, bars.scale);
        Plot plot;
        plot.title = app.tr("énergie non émise / émise", "unshot / emitted energy");
        plot.xLabel = app.tr("tirs", "shots");
        plot.logY = true, plot.integerX = true;
        const bool largest = order_ == ShootingOrder::LargestUnshot;
        const char* names[2] = {"ΔB·A max", "séquentiel"};
        const char* namesEn[2] = {"ΔB·A max", "sequential"};
        // Each order keeps its colour whichever is running (o swaps the orders, not the colours)
        const Rgba colours[2] = {yellow, Rgba(0.4f, 0.8f, 1)}; // ΔB·A max, sequential
        plot.series.push_back({other_, colours[largest], app.tr(names[largest], namesEn[largest])});
        plot.series.push_back(
            {curve(), colours[!largest], app.tr(names[!largest], namesEn[!largest])});
        const PlacedPanel box = app.panel("plot");
        PlotFrame frame{box.rect.x, box.rect.y, box.rect.w, box.rect.h, 24 * box.scale};
        drawPlot(paint, app.text(), plot, frame, [&](double v) { return app.number(v, 2); });
        paint.flush({false, false});
    }

    void overlay(App& app, Overlay& o) override {
        o.formula("ΔR = ρⱼ ΔBₚ Fₚⱼ Aₚ / Aⱼ ;   ΔBⱼ += ΔR ;   Bⱼ += ΔR ;   ΔBₚ = 0");
        o.value(std::to_string(mesh_.patches.size()) +
                app.tr(" patchs émettent, ", " patches shoot, ") +
                std::to_string(mesh_.elements.size()) +
                app.tr(" éléments reçoivent", " elements receive"));
        o.value(app.tr("tirs : ", "shots: ") + std::to_string(solver_->shots()) +
                app.tr(" (dont ", " (") + std::to_string(solver_->repeatShots()) +
                app.tr(" d’un patch qui avait déjà tiré)", " by a patch that had shot before)") +
                app.tr(", énergie non émise : ", ", unshot energy: ") +
                app.number(100 * solver_->unshotFraction(), 3) + " %");
        o.note(app.tr(order_ == ShootingOrder::LargestUnshot
                          ? "ordre : le plus grand ΔB·A d’abord (o : séquentiel)"
                          : "ordre : séquentiel (o : le plus grand ΔB·A d’abord)",
                      order_ == ShootingOrder::LargestUnshot
                          ? "order: largest ΔB·A first (o: sequential)"
                          : "order: sequential (o: largest ΔB·A first)"));
        o.note(ambient_ ? app.tr("terme ambiant affiché : B + ρ·ambiant (a : sans)",
                                 "ambient term shown: B + ρ·ambient (a: without)")
                        : app.tr("sans terme ambiant (a : avec)", "no ambient term (a: with it)"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<space>", "un tir", "one shot"},
                {"t", "dix tirs", "ten shots"},
                {"a", "terme ambiant", "ambient term"},
                {"o", "ordre : ΔB·A max / séquentiel", "order: largest ΔB·A / sequential"}};
    }

  private:
    void restart() {
        ProgressiveOptions options;
        options.order = order_;
        solver_ = std::make_unique<ProgressiveSolver>(mesh_, *rows_, options);
        shooter_ = -1;
    }

    void shoot(int shots) {
        for (int i = 0; i < shots; ++i) {
            int p = solver_->shoot();
            if (p >= 0) shooter_ = p;
        }
        if (shooter_ >= 0) updateItems();
    }

    // The last item buffer, each cell in the colour of the element it sees (black: nothing).
    void updateItems() {
        const std::vector<uint32_t>& ids = hemicubes_->items();
        const int size = hemicubes_->hemicube().imageSize();
        const std::vector<Radiosity>& B = solver_->displayRadiosity();
        Image8 image(size, size);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                uint32_t id = ids[size_t((size - 1 - y) * size + x)]; // rows bottom first
                std::uint8_t* px = image.at(x, y);
                for (int c = 0; c < 3; ++c)
                    px[c] = id ? toByte(B[id - 1][c] / pi, style_.tonemap) : 0;
                px[3] = 255;
            }
        items_->set(image);
    }

    // One bar per patch: its unshot energy ΔB·A (all bands), in its surface's colour, relative
    // to the largest; the next shooter's bar in pink.
    void drawBars(App& app, double x, double y, double w, double h, double s) {
        Painter& paint = app.painter();
        paint.rect(x, y, w, h, Rgba(0, 0, 0, 0.65f));
        const size_t n = mesh_.patches.size();
        std::vector<double> rows[2];
        for (size_t p = 0; p < n; ++p)
            rows[0].push_back(solver_->patchReceivedPower(int(p))),
                rows[1].push_back(solver_->patchUnshotPower(int(p)));
        const int next = solver_->nextShooter();
        const double pad = 10 * s, barW = (w - 2 * pad) / double(n), rowH = (h - 2 * pad) / 2;
        const char* names[2][2] = {{"(B − E)·A reçu", "(B − E)·A received"},
                                   {"ΔB·A pas encore émis", "ΔB·A not shot yet"}};
        // Each row: its caption with its scale (the value of a full bar, in watts), then the
        // bars below it, never reaching up into it; a faint line marks the full height
        TextRenderer& text = app.text();
        const double ts = std::max(22 * s, text.minimumSize()), captionH = text.lineHeight(ts);
        const double watts = scene_.metresPerUnit * scene_.metresPerUnit; // (W/m²)·unit² -> W
        for (int r = 0; r < 2; ++r) {
            const double largest = *std::max_element(rows[r].begin(), rows[r].end()),
                         base = y + pad + rowH * (r + 1) - 2 * s,
                         full = std::max(0.0, rowH - captionH - 6 * s);
            for (size_t p = 0; p < n && largest > 0; ++p) {
                double bh = full * rows[r][p] / largest;
                Rgb rho = mesh_.surfaceRho[size_t(mesh_.patches[p].surface)];
                Rgba colour = r == 1 && int(p) == next
                                  ? pink
                                  : Rgba(glm::sqrt(rho / std::max({rho.r, rho.g, rho.b})) * 0.8);
                paint.rect(x + pad + barW * double(p), base - bh, std::max(barW - 1, 1.0), bh,
                           colour);
            }
            paint.rect(x + pad, base - full - s, w - 2 * pad, std::max(1.0, s),
                       Rgba(0.7f, 0.7f, 0.7f, 0.5f));
            const std::string scale = largest > 0 ? app.tr(" — barre pleine : ", " — full bar: ") +
                                                        app.number(largest * watts, 2) + " W"
                                                  : app.tr(" — tout à 0", " — all 0");
            text.add(app.tr(names[r][0], names[r][1]) + scale, x + pad,
                     y + pad + rowH * r + text.ascent(ts), ts, Rgba(0.9f, 0.9f, 0.9f));
        }
    }

    std::vector<vec2> curve() const {
        std::vector<vec2> points{{0, 1}};
        for (const ShotRecord& r : solver_->history()) points.push_back({r.shot, r.unshotFraction});
        return points;
    }

    Scene scene_ = cornellBox();
    Mesh mesh_;
    std::unique_ptr<HemicubeRenderer> hemicubes_;
    std::unique_ptr<HemicubeRow> rows_;
    std::unique_ptr<ProgressiveSolver> solver_;
    std::unique_ptr<SceneRenderer> renderer_;
    std::unique_ptr<ImageQuad> items_;
    SceneStyle style_;
    ShootingOrder order_ = ShootingOrder::LargestUnshot;
    bool ambient_ = false;
    int shooter_ = -1;        // the patch that shot last
    std::vector<vec2> other_; // the unshot curve of the other order, when it ran
};

} // namespace

RAD_DEMO_MAIN(ProgressiveDemo)
