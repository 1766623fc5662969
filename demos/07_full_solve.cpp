// Step 7 — the linear system, solved by Gauss-Seidel.
//
// In the library: core/solvers/radiosity_system.h (RadiositySystem: F, gather, the residual),
// core/solvers/gauss_seidel.h (GaussSeidel::update: one sweep), core/solvers/jacobi.h.
//
// The energy balance of every element i, with reciprocity A_i F_ij = A_j F_ji, gives n linear
// equations in the n radiosities:
//     B_i − ρ_i Σ_j F_ij B_j = E_i        (once per colour band: red, green, blue)
// First F: one hemicube per element gives its whole row (step 6); the inset at the right shows
// the n × n matrix filling in, row by row (log colour scale; black: the element does not see j).
// Then each `space` is one Gauss-Seidel sweep: every B_i takes E_i + ρ_i Σ_j F_ij B_j with the
// newest values of the others, and the picture brightens bounce by bounce. Jacobi (every B_i
// from the previous sweep only) is the comparison: the plot shows both residuals against the
// sweep, Gauss-Seidel falling faster.
//
// Keys: space one sweep, j Gauss-Seidel / Jacobi (each keeps its own solution and curve),
// c all bands / red / green / blue; and the shell's keys (h lists them).
#include "core/display/camera_matrices.h"
#include "core/display/colour_scale.h"
#include "core/formfactors/recorded_rows.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/gauss_seidel.h"
#include "core/solvers/jacobi.h"
#include "gl/hemicube_renderer.h"
#include "gl/image_quad.h"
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

const char* bandNames[4][2] = {{"rouge, vert, bleu", "red, green, blue"},
                               {"rouge", "red"},
                               {"vert", "green"},
                               {"bleu", "blue"}};

class FullSolveDemo : public Demo {
  public:
    int courseStep() const override { return 7; }

    void setup(App&) override {
        mesh_ = meshScene(scene_, {0, elementSize});
        renderer_ = std::make_unique<SceneRenderer>(mesh_);
        HemicubeSettings settings;
        settings.resolution = hemicubeResolution;
        hemicubes_ = std::make_unique<HemicubeRenderer>(mesh_, settings);
        matrix_ = std::make_unique<ImageQuad>();
        style_.shading = Shading::flat; // the unknowns are the elements' radiosities
        style_.tonemap.exposure = equilibriumExposure(mesh_);
    }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.25); // room around the box for the matrix and the plot
        rows_.clear();
        gaussSeidel_.reset(), jacobi_.reset(), system_.reset();
        useJacobi_ = false;
        band_ = 0;
        fillStart_ = app.now();
        if (app.offscreen()) buildRows(app, 1e9); // one frame only: build F at once
        updateMatrixImage();
    }

    void step(App& app) override {
        buildRows(app, 1e9); // F must be complete before the first sweep
        if (useJacobi_)
            jacobi_->sweep();
        else
            gaussSeidel_->sweep();
    }

    bool key(App&, int k) override {
        if (k == 'j')
            useJacobi_ = !useJacobi_;
        else if (k == 'c')
            band_ = (band_ + 1) % 4;
        else
            return false;
        return true;
    }

    Bounds subject(const App&) const override {
        return renderer_->bounds(); // the box
    }

    void panels(App&, std::vector<PanelRequest>& p) override {
        p.push_back({"matrix", 340, 440}); // F, then its caption
        p.push_back({"plot", 480, 300});
    }

    void draw(App& app) override {
        if (!system_) buildRows(app, rowBudget); // a few rows per frame, then show them
        app.animate(!system_);
        // The scene in the current radiosities (B = E until the first sweep), one band or all.
        std::vector<Radiosity> B = system_ ? solution() : emission();
        if (band_ > 0)
            for (Radiosity& b : B) b = Rgb(b[band_ - 1]);
        showRadiosity(*renderer_, mesh_, B);
        renderer_->draw(app.clipFromWorld(renderer_->bounds()), style_);
        // The matrix F, top right: row i (shooter) downwards, column j (receiver) across.
        const PlacedPanel at = app.panel("matrix");
        const double s = at.scale, side = at.rect.w, x = at.rect.x, y = at.rect.y;
        const double line = (at.rect.h - side) / 2.6; // the caption's two lines below F
        matrix_->draw(x, y, side, side, app.width(), app.height());
        Painter& paint = app.painter();
        paint.begin2D(app.width(), app.height());
        paint.frame(x, y, side, side, Rgba(0.8f, 0.8f, 0.8f), 2 * s);
        const Rgba ink(0.9f, 0.9f, 0.9f);
        app.text().add(app.tr("F (ligne i : émetteur,", "F (row i: shooter,"), x, y + side + line,
                       24 * s, ink);
        app.text().add(app.tr("colonne j : récepteur)", "column j: receiver)"), x,
                       y + side + 2.2 * line, 24 * s, ink);
        // The residual of each solver against its sweeps.
        Plot plot;
        plot.title = app.tr("résidu relatif", "relative residual");
        plot.xLabel = app.tr("balayages", "sweeps");
        plot.logY = true, plot.integerX = true;
        plot.series.push_back({curve(gaussSeidel_.get()), Rgba(1, 0.8f, 0.3f), "Gauss-Seidel"});
        plot.series.push_back({curve(jacobi_.get()), Rgba(0.4f, 0.8f, 1), "Jacobi"});
        const PlacedPanel box = app.panel("plot");
        PlotFrame frame{box.rect.x, box.rect.y, box.rect.w, box.rect.h, 24 * box.scale};
        drawPlot(paint, app.text(), plot, frame, [&](double v) { return app.number(v, 2); });
        paint.flush({false, false});
    }

    void overlay(App& app, Overlay& o) override {
        const size_t n = mesh_.elements.size();
        o.formula("Bᵢ − ρᵢ Σⱼ Fᵢⱼ Bⱼ = Eᵢ");
        o.formula(app.tr("Gauss-Seidel : Bᵢ ← Eᵢ + ρᵢ Σⱼ Fᵢⱼ Bⱼ (valeurs les plus récentes)",
                         "Gauss-Seidel: Bᵢ ← Eᵢ + ρᵢ Σⱼ Fᵢⱼ Bⱼ (newest values)"));
        o.value(app.tr("n = ", "n = ") + std::to_string(n) +
                app.tr(" éléments, F : n² = ", " elements, F: n² = ") +
                app.count(long(n) * long(n)) + app.tr(" facteurs de forme", " form factors"));
        if (!system_) {
            o.value(app.tr("hémicubes : ligne ", "hemicubes: row ") + std::to_string(rows_.size()) +
                    " / " + std::to_string(n));
        } else {
            o.value(app.tr("Σⱼ Fᵢⱼ moyen = ", "mean Σⱼ Fᵢⱼ = ") +
                    app.number(checks_.meanRowSum, 4) +
                    app.tr("  (< 1 : la boîte est ouverte devant)",
                           "  (< 1: the box is open at the front)"));
            const auto& history = useJacobi_ ? jacobi_->history() : gaussSeidel_->history();
            double r = useJacobi_ ? jacobi_->residual() : gaussSeidel_->residual();
            o.value(app.tr("Fᵢᵢ = 0 (un élément plan ne se voit pas) : max Fᵢᵢ = ",
                           "Fᵢᵢ = 0 (a plane element does not see itself): max Fᵢᵢ = ") +
                    app.number(checks_.largestSelf, 2) +
                    app.tr("    réciprocité Aᵢ Fᵢⱼ = Aⱼ Fⱼᵢ : écart médian ",
                           "    reciprocity Aᵢ Fᵢⱼ = Aⱼ Fⱼᵢ: median gap ") +
                    app.number(100 * checks_.medianReciprocity, 2) + " %");
            const size_t k = history.size();
            o.value((useJacobi_ ? std::string("Jacobi") : std::string("Gauss-Seidel")) +
                    app.tr(" : balayage ", ": sweep ") + std::to_string(k) +
                    app.tr(", résidu ", ", residual ") + app.number(r, 3) +
                    (k == 0 ? app.tr("  (B = E : seule la lumière brille)",
                                     "  (B = E: only the light shines)")
                     : useJacobi_
                         ? app.tr("  : la lumière de ", "  : the light of ") + std::to_string(k) +
                               app.tr(" rebond(s) au plus", " bounce(s) at most")
                         : app.tr("  : au moins ", "  : at least ") + std::to_string(k) +
                               app.tr(" rebond(s), plus dans le même balayage",
                                      " bounce(s), more within the sweep")));
        }
        o.note(app.tr("courbes : jaune Gauss-Seidel, bleu Jacobi",
                      "curves: yellow Gauss-Seidel, blue Jacobi"));
        o.note(app.tr("bandes affichées : ", "bands shown: ") +
               app.tr(bandNames[band_][0], bandNames[band_][1]) +
               app.tr("  (un système par bande : ρ et E diffèrent)",
                      "  (one system per band: ρ and E differ)"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"espace", "un balayage du solveur", "one sweep of the solver"},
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
        updateMatrixImage();
        if (rows_.size() < n) return;
        RecordedRows recorded(rows_, n, "hemicube");
        system_ = std::make_unique<RadiositySystem>(mesh_, recorded);
        gaussSeidel_ = std::make_unique<GaussSeidel>(*system_);
        jacobi_ = std::make_unique<Jacobi>(*system_);
        startResidual_ = gaussSeidel_->residual(); // both start from B = E
        checks_ = checkFormFactors(*system_);
    }

    // The matrix as an n × n image: log colour of F_ij, black where F_ij = 0 or not yet built.
    void updateMatrixImage() {
        const int n = int(mesh_.elements.size());
        Image8 image(n, n);
        ColourScale scale{1e-4, 0.1, true};
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                double f = size_t(i) < rows_.size() ? rows_[size_t(i)][size_t(j)] : 0;
                Rgb c = f > 0 ? scaleColour(scale.position(f)) : Rgb(0.0);
                std::uint8_t* px = image.at(j, i);
                px[0] = std::uint8_t(c.r * 255), px[1] = std::uint8_t(c.g * 255);
                px[2] = std::uint8_t(c.b * 255), px[3] = 255;
            }
        matrix_->set(image);
    }

    std::vector<Radiosity> solution() const {
        return useJacobi_ ? jacobi_->radiosity() : gaussSeidel_->radiosity();
    }
    std::vector<Radiosity> emission() const {
        std::vector<Radiosity> E;
        for (const Element& e : mesh_.elements) E.push_back(mesh_.emission(e));
        return E;
    }
    template <class Solver> std::vector<vec2> curve(const Solver* solver) {
        if (!solver) return {};
        std::vector<vec2> points{{0, startResidual_}};
        for (const IterationRecord& r : solver->history())
            points.push_back({r.iteration, r.residual});
        return points;
    }

    Scene scene_ = cornellBox();
    Mesh mesh_;
    std::unique_ptr<SceneRenderer> renderer_;
    std::unique_ptr<HemicubeRenderer> hemicubes_;
    std::unique_ptr<ImageQuad> matrix_;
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
