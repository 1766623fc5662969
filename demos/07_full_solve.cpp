// Step 7 — the linear system, solved by Gauss-Seidel.
//
// In the library: core/solvers/radiosity_system.h (RadiositySystem: F, gather, the residual),
// core/solvers/gauss_seidel.h (GaussSeidel::update: one sweep), core/solvers/jacobi.h.
//
// The energy balance of every element i, with reciprocity A_i F_ij = A_j F_ji, gives n linear
// equations in the n radiosities:
//     B_i − ρ_i Σ_j F_ij B_j = E_i        (once per colour band: red, green, blue)
// First F: one hemicube per element gives its row (step 6); the inset shows the n × n matrix
// filling in row by row (log colours; black: i does not see j). Then each `space` is one
// Gauss-Seidel sweep, B_i ← E_i + ρ_i Σ_j F_ij B_j with the others' newest values: the box
// brightens bounce by bounce (the strip keeps sweeps 1, 2, 3). Jacobi, from the previous sweep
// only, is the comparison: k sweeps hold exactly k bounces, and its residual (plot) falls slower.
// F costs n² to compute, to store and per sweep (the overlay gives it for n and for 4n).
//
// Keys: space one sweep, j Gauss-Seidel / Jacobi (each keeps its own solution and curve),
// c all bands / red / green / blue; and the shell's keys (h lists them).
#include "core/display/axis_ticks.h"
#include "core/display/camera_matrices.h"
#include "core/display/matrix_image.h"
#include "core/formfactors/recorded_rows.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/gauss_seidel.h"
#include "core/solvers/jacobi.h"
#include "gl/hemicube_renderer.h"
#include "gl/image_quad.h"
#include "gl/image_strip.h"
#include "gl/legend.h"
#include "gl/plot.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <memory>

namespace {

using namespace rad;

constexpr double elementSize = 110; // mm: a coarse mesh, so that F (n² numbers) stays small
constexpr int hemicubeResolution = 64;
constexpr double rowBudget = 0.03;  // seconds of hemicubes per frame while F is being built
constexpr double fillSeconds = 6.0; // F fills in over this long at least, so that it is seen
constexpr int thumbnailSize = 192;  // pixels of each image of the strip after sweeps 1, 2, 3

const char* bandNames[4][2] = {{"rouge, vert, bleu", "red, green, blue"},
                               {"rouge", "red"},
                               {"vert", "green"},
                               {"bleu", "blue"}};

class FullSolveDemo : public Demo {
  public:
    int courseStep() const override { return 7; }
    std::string code() const override {
        return "common/core/solvers/gauss_seidel.h — GaussSeidel::update()";
    }

    void setup(App&) override {
        mesh_ = meshScene(scene_, {0, elementSize});
        renderer_ = std::make_unique<SceneRenderer>(mesh_);
        hemicubes_ = std::make_unique<HemicubeRenderer>(
            mesh_, HemicubeSettings{.resolution = hemicubeResolution});
        matrix_ = std::make_unique<ImageQuad>();
        for (auto& strip : strips_) strip = std::make_unique<ImageStrip>(3);
        style_.shading = Shading::flat; // the unknowns are the elements' radiosities
        style_.tonemap.exposure = equilibriumExposure(mesh_);
    }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.25); // room around the box for the matrix and the plot
        rows_.clear();
        gaussSeidel_.reset(), jacobi_.reset(), system_.reset();
        for (auto& strip : strips_) strip->clear();
        useJacobi_ = false, band_ = 0;
        fillStart_ = app.now();
        buildRows(app, app.offscreen() ? 1e9 : 0); // offscreen, one frame only: F at once
    }

    void step(App& app) override {
        buildRows(app, 1e9); // F must be complete before the first sweep
        IterativeSolver& solver = solverShown();
        solver.sweep();
        // The image after sweeps 1, 2 and 3, kept for the strip (all bands, the box's view).
        const int k = solver.iterations();
        if (k > 3) return;
        showRadiosity(*renderer_, mesh_, solver.radiosity());
        strips_[useJacobi_]->set(k - 1, renderImage(*renderer_, scene_.viewCamera(), thumbnailSize,
                                                    thumbnailSize, style_));
    }

    bool key(App&, int k) override {
        if (k == 'j') useJacobi_ = !useJacobi_;
        if (k == 'c') band_ = (band_ + 1) % 4;
        return k == 'j' || k == 'c';
    }

    Bounds subject(const App&) const override { return renderer_->bounds(); } // the box

    void panels(App&, std::vector<PanelRequest>& p) override {
        p.push_back({"matrix", 420, 400}); // F and its colour scale, then its caption
        p.push_back({"plot", 480, 300});
        p.push_back({"bounces", 480, 200}); // a caption, then three images
    }

    void draw(App& app) override {
        if (!system_) buildRows(app, rowBudget); // a few rows per frame, then show them
        app.animate(!system_);
        // The scene in the current radiosities (B = E until the first sweep), one band or all.
        std::vector<Radiosity> B = solution();
        if (band_ > 0)
            for (Radiosity& b : B) b = Rgb(b[band_ - 1]);
        showRadiosity(*renderer_, mesh_, B);
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
        drawMatrix(app, app.panel("matrix"));
        Painter& paint = app.painter();
        // The residual of each solver against its sweeps.
        Plot plot;
        plot.title = app.tr("résidu relatif", "relative residual");
        plot.xLabel = app.tr("balayages", "sweeps");
        plot.logY = true, plot.integerX = true;
        plot.series.push_back({residualCurve(gaussSeidel_.get(), startResidual_),
                               Rgba(1, 0.8f, 0.3f), "Gauss-Seidel"});
        plot.series.push_back(
            {residualCurve(jacobi_.get(), startResidual_), Rgba(0.4f, 0.8f, 1), "Jacobi"});
        const PlacedPanel box = app.panel("plot");
        PlotFrame frame{box.rect.x, box.rect.y, box.rect.w, box.rect.h, 24 * box.scale};
        drawPlot(paint, app.text(), plot, frame, [&](double v) { return app.number(v, 2); });
        // The strip: the box after sweeps 1, 2 and 3 of the solver shown, black until then.
        const PlacedPanel strip = app.panel("bounces");
        strips_[useJacobi_]->draw(
            paint, app.text(),
            useJacobi_ ? app.tr("après 1, 2, 3 rebonds (Jacobi)", "after 1, 2, 3 bounces (Jacobi)")
                       : app.tr("après les balayages 1, 2, 3", "after sweeps 1, 2, 3"),
            strip.rect.x, strip.rect.y, strip.rect.w, strip.rect.h, 24 * strip.scale, app.width(),
            app.height());
    }

    void values(const App&, std::vector<std::pair<std::string, double>>& v) const override {
        v.push_back({"rows", double(rows_.size())});
        if (!system_) return;
        v.push_back({"mean_row_sum", checks_.meanRowSum});
        const IterativeSolver& shown =
            useJacobi_ ? static_cast<const IterativeSolver&>(*jacobi_) : *gaussSeidel_;
        v.push_back({"sweeps", double(shown.iterations())});
        v.push_back({"residual", shown.residual()});
    }

    void overlay(App& app, Overlay& o) override {
        const size_t n = mesh_.elements.size();
        o.formula("Bᵢ − ρᵢ Σⱼ Fᵢⱼ Bⱼ = Eᵢ");
        if (useJacobi_)
            o.formula(app.tr("Jacobi : Bᵢ ← Eᵢ + ρᵢ Σⱼ Fᵢⱼ Bⱼ (valeurs du balayage précédent)",
                             "Jacobi: Bᵢ ← Eᵢ + ρᵢ Σⱼ Fᵢⱼ Bⱼ (the previous sweep's values)"));
        else
            o.formula(app.tr("Gauss-Seidel : Bᵢ ← Eᵢ + ρᵢ Σⱼ Fᵢⱼ Bⱼ (valeurs les plus récentes)",
                             "Gauss-Seidel: Bᵢ ← Eᵢ + ρᵢ Σⱼ Fᵢⱼ Bⱼ (newest values)"));
        const auto kB = [&](std::uint64_t b) {
            return app.count(long(b + 500) / 1000) + app.tr("\u00a0ko", "\u00a0kB");
        };
        o.value(app.tr("n = ", "n = ") + app.count(long(n)) +
                app.tr(" éléments, F : n² = ", " elements, F: n² = ") + app.count(long(n * n)) +
                app.tr(" facteurs, ", " factors, ") + kB(matrixBytes(n)) +
                app.tr(" (4n : ", " (4n: ") + kB(matrixBytes(4 * n)) + ")");
        if (!system_) {
            o.value(app.tr("hémicubes : ligne ", "hemicubes: row ") + std::to_string(rows_.size()) +
                    " / " + std::to_string(n));
        } else {
            o.value(app.tr("Σⱼ Fᵢⱼ moyen = ", "mean Σⱼ Fᵢⱼ = ") +
                    app.number(checks_.meanRowSum, 4) +
                    app.tr(" (< 1 : boîte ouverte devant)", " (< 1: the box is open in front)") +
                    app.tr(", max Fᵢᵢ = ", ", max Fᵢᵢ = ") + app.number(checks_.largestSelf, 2));
            // Fᵢⱼ comes from i's hemicube and Fⱼᵢ from j's: their gap is the hemicubes' error
            o.value(app.tr("réciprocité Aᵢ Fᵢⱼ = Aⱼ Fⱼᵢ : écart médian ",
                           "reciprocity Aᵢ Fᵢⱼ = Aⱼ Fⱼᵢ: median gap ") +
                    app.number(100 * checks_.medianReciprocity, 2) +
                    app.tr(" % (erreur des hémicubes)", " % (the hemicubes' error)"));
            const std::string k = std::to_string(solverShown().iterations());
            o.value(app.tr("balayage ", "sweep ") + k + app.tr(", résidu ", ", residual ") +
                    app.number(solverShown().residual(), 3) +
                    (k == "0"     ? app.tr(" : seule la lumière brille", ": only the light shines")
                     : useJacobi_ ? app.tr(" : ", ": ") + k +
                                        app.tr(" rebond(s) au plus", " bounce(s) at most")
                                  : app.tr(" : ", ": ") + k +
                                        app.tr(" rebond(s) ou plus", " bounce(s) or more")));
        }
        o.note(app.tr("bandes : ", "bands: ") + app.tr(bandNames[band_][0], bandNames[band_][1]) +
               app.tr(" (un système par bande)", " (one system per band)"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<space>", "un balayage du solveur", "one sweep of the solver"},
                {"j", "Gauss-Seidel / Jacobi", "Gauss-Seidel / Jacobi"},
                {"c", "toutes les bandes / rouge / vert / bleu", "all bands / red / green / blue"}};
    }

  private:
    // Rows of F by hemicubes, for at most `budget` seconds; assembles the system when complete.
    void buildRows(App& app, double budget) {
        const size_t n = mesh_.elements.size();
        if (system_) return;
        HemicubeRow hemicube(*hemicubes_);
        const double start = app.now();
        // In the window, at most the share of the rows that fillSeconds allow so far.
        const size_t allowed =
            budget > 1 ? n
                       : std::min(n, size_t(double(n) * (start - fillStart_) / fillSeconds) + 1);
        while (rows_.size() < allowed && app.now() - start < budget) {
            Shooter shooter{mesh_.elementPolygon(int(rows_.size())), 1, {int(rows_.size())}, {}};
            rows_.emplace_back();
            hemicube.computeRow(shooter, rows_.back());
        }
        // F as an n × n image: log colour of F_ij, black where F_ij = 0 or not yet built.
        matrix_->set(matrixImage(rows_, int(n), matrixScale));
        if (rows_.size() < n) return;
        RecordedRows recorded(rows_, n, "hemicube");
        system_ = std::make_unique<RadiositySystem>(mesh_, recorded);
        gaussSeidel_ = std::make_unique<GaussSeidel>(*system_);
        jacobi_ = std::make_unique<Jacobi>(*system_);
        startResidual_ = gaussSeidel_->residual(); // both start from B = E
        checks_ = checkFormFactors(*system_);
    }

    // The matrix F in its panel: row i (shooter) downwards, column j (receiver) across, its
    // colour scale at the right (a value per decade), the caption below, wrapped to the panel.
    void drawMatrix(App& app, const PlacedPanel& at) {
        if (!at.shown()) return;
        TextRenderer& text = app.text();
        Painter& paint = app.painter();
        const double s = at.scale, ts = std::max(24 * s, text.minimumSize()), x = at.rect.x,
                     y = at.rect.y;
        const auto format = [&](double v) { return app.number(v, 1); };
        double labelW = 0;
        for (double v : scaleTicks(matrixScale, 5))
            labelW = std::max(labelW, text.width(format(v), ts));
        const double barW = 0.5 * ts, legendW = 0.5 * ts + barW + 12 + labelW;
        const std::vector<std::string> caption = wrapText(
            text,
            app.tr("Fᵢⱼ : ligne i → colonne j (noir : 0)", "Fᵢⱼ: row i → column j (black: 0)"), ts,
            Weight::regular, at.rect.w);
        const double lh = text.lineHeight(ts), captionH = double(caption.size()) * lh;
        const double side =
            std::max(1.0, std::min(at.rect.w - legendW, at.rect.h - captionH - 0.3 * ts));
        matrix_->draw(x, y, side, side, app.width(), app.height());
        paint.begin2D(app.width(), app.height());
        paint.frame(x, y, side, side, Rgba(0.8f, 0.8f, 0.8f), 2 * s);
        LegendStyle legend{x + side + 0.5 * ts, y + 0.5 * ts, barW, side - ts, ts};
        drawLegend(paint, text, matrixScale, "", legend, format);
        for (size_t k = 0; k < caption.size(); ++k)
            text.add(caption[k], x, y + side + 0.3 * ts + text.ascent(ts) + double(k) * lh, ts,
                     Rgba(0.9f, 0.9f, 0.9f));
    }

    IterativeSolver& solverShown() {
        return useJacobi_ ? static_cast<IterativeSolver&>(*jacobi_) : *gaussSeidel_;
    }
    std::vector<Radiosity> solution() const {
        if (system_) return useJacobi_ ? jacobi_->radiosity() : gaussSeidel_->radiosity();
        std::vector<Radiosity> E; // B = E before the first sweep
        for (const Element& e : mesh_.elements) E.push_back(mesh_.emission(e));
        return E;
    }

    const ColourScale matrixScale{1e-4, 0.1, true}; // F's colours: log, from 10⁻⁴ to 10⁻¹
    Scene scene_ = cornellBox();
    Mesh mesh_;
    std::unique_ptr<SceneRenderer> renderer_;
    std::unique_ptr<HemicubeRenderer> hemicubes_;
    std::unique_ptr<ImageQuad> matrix_;
    std::unique_ptr<ImageStrip> strips_[2]; // Gauss-Seidel's, Jacobi's: after sweeps 1, 2, 3
    SceneStyle style_;
    std::vector<std::vector<double>> rows_; // rows of F built so far
    std::unique_ptr<RadiositySystem> system_;
    std::unique_ptr<GaussSeidel> gaussSeidel_;
    std::unique_ptr<Jacobi> jacobi_;
    double startResidual_ = 0, fillStart_ = 0;
    FormFactorChecks checks_;
    bool useJacobi_ = false;
    int band_ = 0; // 0 all, 1 red, 2 green, 3 blue
};

} // namespace

RAD_DEMO_MAIN(FullSolveDemo)
