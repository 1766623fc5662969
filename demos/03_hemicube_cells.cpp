// Step 3 — the hemicube and its cells.
//
// In the library: core/formfactors/hemicube.h (Hemicube::init: the faces and the ΔF table;
// cellCentreDelta; Hemicube::faceSum, Hemicube::totalSum).
//
// The hemisphere is replaced by the upper half of a cube centred on dAi: a top face and four
// half side faces, cut into identical square cells. Each cell p carries its delta form factor
//     ΔFp = cos θi cos θp / (π r²) · ΔA
// which, for a unit hemicube and a cell centre (x, y, z), is ΔA / (π (x² + y² + 1)²) on the top
// and z ΔA / (π (y² + z² + 1)²) on the sides x = ±1, z ΔA / (π (x² + z² + 1)²) on the sides
// y = ±1. The colours show them (log scale, see the legend):
// largest straight above dAi, smallest near the horizon. Together they add up to 1: the sum of
// the course's cell-centre values approaches 1 as the cells shrink, the exact cell integrals
// give 1 at any resolution; the overlay shows both, and each face's share.
//
// Keys: u fold / unfold the hemicube into a cross, + / - resolution, c cell-centre or exact
// table; and the shell's keys (h lists them).
#include "core/display/colour_scale.h"
#include "core/formfactors/hemicube.h"
#include "gl/hemicube_view.h"
#include "gl/legend.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace rad;

const char* faceNames[hemicubeFaceCount][2] = {{"dessus", "top"},
                                               {"côté +u", "side +u"},
                                               {"côté −u", "side −u"},
                                               {"côté +v", "side +v"},
                                               {"côté −v", "side −v"}};

class HemicubeCellsDemo : public Demo {
  public:
    int courseStep() const override { return 3; }
    std::string code() const override {
        return "common/core/formfactors/hemicube.h — Hemicube::init()";
    }

    void reset(App& app) override {
        resolution_ = 8;
        unfolded_ = false;
        exactTable_ = false;
        app.camera() =
            Camera{{3.0, 2.9, 3.6}, {-1.3, 0.25, 0.5}, {0, 1, 0}, 40}; // the cube right of the text
        update();
    }

    bool key(App&, int k) override {
        if (k == 'u')
            unfolded_ = !unfolded_;
        else if (k == 'c')
            exactTable_ = !exactTable_;
        else if (k == '+' || k == '-') {
            if (setBounded(resolution_, k == '+' ? resolution_ * 2 : resolution_ / 2, 2, 128))
                update();
        } else
            return false;
        return true;
    }

    void step(App& app) override { key(app, 'u'); }

    Bounds subject(const App&) const override {
        return Bounds{{-1, 0, -1}, {1, 1.5, 1}}; // the cube (or its cross) and the normal
    }

    void panels(App&, std::vector<PanelRequest>& p) override { p.push_back({"legend", 200, 600}); }

    void draw(App& app) override {
        Painter& paint = app.painter();
        paint.begin3D(app.clipFromWorld(Bounds{{-2, 0, -2}, {2, 1, 2}}), app.width(), app.height());
        const Hemicube& cube = exactTable_ ? exact_ : centre_;
        HemicubeView view;
        view.unfolded = unfolded_;
        drawHemicubeCells(paint, cube, frame_, view, [&](HemicubeFace f, int i, int j) {
            return Rgba(scaleColour(scale_.position(cube.cellDelta(f, i, j))));
        });
        // dAi, at the centre of the base: inside the folded cube the faces hide it (drawn over
        // them it would seem to lie on the front face); unfolded, on the top face.
        paint.point(frame_.origin + frame_.n * (unfolded_ ? 0.01 : 0.0), Rgba(1, 1, 1), 10);
        paint.flush();
        paint.arrow(frame_.origin, frame_.toWorld({0, 0, unfolded_ ? 0.8 : 1.5}), Rgba(1, 1, 1), 3);
        paint.flush({false, false});
        app.label(frame_.toWorld({0.15, 0.15, unfolded_ ? 0.9 : 1.6}), "n", Rgba(1, 1, 1), 32);
        // The legend, where the layout put it.
        const PlacedPanel at = app.panel("legend");
        if (!at.shown()) return;
        const double s = at.scale;
        paint.begin2D(app.width(), app.height());
        LegendStyle legend;
        legend.x = at.rect.x + 10 * s, legend.y = at.rect.y + 50 * s, legend.width = 36 * s,
        legend.height = 520 * s;
        legend.textSize = 26 * s;
        drawLegend(paint, app.text(), scale_, "ΔF", legend,
                   [&](double v) { return app.number(v, 2); });
        paint.flush({false, false});
    }

    void values(const App&, std::vector<std::pair<std::string, double>>& v) const override {
        v.push_back({"resolution", resolution_});
        v.push_back({"sum_centre", centre_.totalSum()});
        v.push_back({"sum_exact", exact_.totalSum()});
    }

    void overlay(App& app, Overlay& o) override {
        const Hemicube& cube = exactTable_ ? exact_ : centre_;
        o.formula(
            app.tr("dessus : ΔF = ΔA / (π (x² + y² + 1)²)", "top: ΔF = ΔA / (π (x² + y² + 1)²)"));
        o.formula(app.tr("côtés ±u (x = ±1) : ΔF = z ΔA / (π (y² + z² + 1)²)",
                         "sides ±u (x = ±1): ΔF = z ΔA / (π (y² + z² + 1)²)"));
        o.formula(app.tr("côtés ±v (y = ±1) : ΔF = z ΔA / (π (x² + z² + 1)²)",
                         "sides ±v (y = ±1): ΔF = z ΔA / (π (x² + z² + 1)²)"));
        o.value(app.tr("résolution R = ", "resolution R = ") + std::to_string(resolution_) + "  (" +
                std::to_string(resolution_ * resolution_ * 3) + app.tr(" cellules)", " cells)"));
        o.value(app.tr("Σ ΔF, valeurs au centre des cellules = ", "Σ ΔF, cell-centre values = ") +
                app.number(centre_.totalSum(), 7));
        o.value(
            app.tr("Σ ΔF, intégrales exactes des cellules = ", "Σ ΔF, exact cell integrals = ") +
            app.number(exact_.totalSum(), 7));
        std::string faces;
        for (int f = 0; f < hemicubeFaceCount; ++f)
            faces += std::string(f ? "   " : "") + app.tr(faceNames[f][0], faceNames[f][1]) + " " +
                     app.number(cube.faceSum(HemicubeFace(f)), 4);
        o.value(faces);
        o.note(app.tr(exactTable_ ? "couleurs : intégrales exactes (c : valeurs au centre)"
                                  : "couleurs : valeurs au centre (c : intégrales exactes)",
                      exactTable_ ? "colours: exact integrals (c: cell-centre values)"
                                  : "colours: cell-centre values (c: exact integrals)"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"u <space>", "déplier / replier l’hémicube", "unfold / fold the hemicube"},
                {"+ -", "plus / moins de cellules", "more / fewer cells"},
                {"c", "table au centre / exacte", "cell-centre / exact table"}};
    }

  private:
    void update() {
        frame_ = tangentFrame({0, 0, 0}, {0, 1, 0});
        centre_.resolution = exact_.resolution = resolution_;
        centre_.rule = DeltaRule::cellCentre;
        exact_.rule = DeltaRule::exact;
        centre_.init();
        exact_.init();
        std::vector<double> all(centre_.delta.begin(), centre_.delta.end());
        all.insert(all.end(), exact_.delta.begin(), exact_.delta.end());
        scale_ = fitScale(all);
    }

    int resolution_ = 8;
    bool unfolded_ = false, exactTable_ = false;
    TangentFrame frame_;
    Hemicube centre_, exact_;
    ColourScale scale_;
};

} // namespace

RAD_DEMO_MAIN(HemicubeCellsDemo)
