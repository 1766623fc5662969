// Step 6 — one hemicube gives a whole row of form factors.
//
// In the library: gl/hemicube_renderer.h (HemicubeRow::computeRow: one hemicube, one row),
// core/formfactors/hemicube.h (Hemicube::addRow: the ΔF of the cells summed per id).
//
// In the Cornell box, the hemicube at the centre of patch i draws the whole scene into its five
// faces with the Z-buffer, every element in its own colour (the item buffer, shown unfolded in
// the inset: one colour per element id). Summing, for every id found, the delta form factors of
// its cells gives the row F(i→1) … F(i→n) at once; the scene is painted with it in false colour
// (log scale, see the legend). In a closed scene the row sums to 1 (all the light leaving i
// lands somewhere). The Cornell box is open at the front, so the overlay compares 1 − Σ with
// the factor from the centre of i to the opening with the blocks in the way, by Monte-Carlo rays
// (its standard error shown), and shows Lambert's unoccluded value beside it.
//
// Keys: ← → previous / next patch (or click a surface), + / - resolution R; and the shell's
// keys (h lists them).
#include "core/display/camera_matrices.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/lambert.h"
#include "core/formfactors/montecarlo.h"
#include "core/geometry/polygon_shapes.h"
#include "core/geometry/ray_polygon.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "gl/hemicube_renderer.h"
#include "gl/hemicube_view.h"
#include "gl/image_quad.h"
#include "gl/legend.h"
#include "gl/scene_renderer.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace {

using namespace rad;

constexpr long long openingRays = 200000; // standard error about 0.0005 for F near 0.05

class HemicubeRowDemo : public Demo {
  public:
    int courseStep() const override { return 6; }
    std::string code() const override {
        return "common/gl/hemicube_renderer.h — HemicubeRow::computeRow()";
    }

    void setup(App&) override {
        scene_ = cornellBox();
        mesh_ = meshScene(scene_, {140, 70});
        elements_ = elementPolygons(mesh_);
        display_ = std::make_unique<SceneRenderer>(mesh_);
    }

    void reset(App& app) override {
        resolution_ = 64;
        // Start on the floor, at the back left, clear of the blocks.
        double best = 1e300;
        for (size_t p = 0; p < mesh_.patches.size(); ++p) {
            if (scene_.surfaces[size_t(mesh_.patches[p].surface)].name != "floor") continue;
            double d = glm::length(mesh_.patches[p].polygon.centroid - point3(130, 0, 470));
            if (d < best) best = d, patch_ = int(p);
        }
        app.camera() = scene_.viewCamera();
        zoom(app.camera(), 1.35); // step back: room for the overlay and the inset
        update();
    }

    bool key(App& app, int k) override {
        int n = int(mesh_.patches.size());
        bool changed = true;
        if (k == key::left || k == key::right)
            patch_ = (patch_ + (k == key::right ? 1 : n - 1)) % n;
        else if (k == '+' || k == '-')
            changed = setBounded(resolution_, k == '+' ? resolution_ * 2 : resolution_ / 2, 4, 512);
        else
            return false;
        if (changed) recompute(app);
        return true;
    }

    bool click(App& app, int x, int y) override {
        // The element under the cursor: a ray from the eye through the pixel, first hit.
        const App::PixelRay ray = app.rayThrough(x, y, display_->bounds());
        double t = 0;
        const int e = firstHit(elements_, ray.nearPoint, ray.direction(), 0, t);
        if (e < 0) return false;
        if (mesh_.elements[size_t(e)].patch == patch_) return true; // the same patch: no work
        patch_ = mesh_.elements[size_t(e)].patch;
        recompute(app);
        return true;
    }

    Bounds subject(const App&) const override {
        return display_->bounds(); // the room
    }

    void panels(App&, std::vector<PanelRequest>& p) override {
        p.push_back({"inset", 372, 412}); // the item buffer under its caption
        p.push_back({"legend", 200, 450});
    }

    void draw(App& app) override {
        glm::dmat4 clip = app.clipFromWorld(display_->bounds());
        SceneStyle style;
        style.shading = Shading::flat;
        style.falseColour = true;
        style.scale = scale_;
        style.wireframe = true;
        style.wireColour = {0.1, 0.1, 0.1};
        display_->draw(clip, style);
        // The shooting patch, outlined.
        Painter& paint = app.painter();
        paint.begin3D(clip, app.width(), app.height());
        const Polygon& shooter = mesh_.patches[size_t(patch_)].polygon;
        paint.outline(shooter.vertices, Rgba(1, 1, 1), 4);
        paint.arrow(shooter.centroid, shooter.centroid + shooter.normal * 120.0, Rgba(1, 1, 1), 3);
        paint.flush({false, false});
        // The item buffer, unfolded: one colour per element id.
        const PlacedPanel at = app.panel("inset");
        if (!at.shown()) return;
        // The caption wrapped to the panel's width, the buffer below it in what is left
        TextRenderer& text = app.text();
        const double s = at.scale, ts = std::max(26 * s, text.minimumSize()),
                     lh = text.lineHeight(ts);
        const std::vector<std::string> caption =
            wrapText(text, app.tr("tampon d’identifiants (déplié)", "item buffer (unfolded)"), ts,
                     Weight::regular, at.rect.w);
        const double captionH = double(caption.size()) * lh + 8 * s;
        const double side = std::max(1.0, std::min(360 * s, at.rect.h - captionH - 12 * s)),
                     x0 = at.rect.x + 6 * s, y0 = at.rect.y + captionH + 6 * s;
        paint.begin2D(app.width(), app.height());
        paint.rect(x0 - 6 * s, y0 - 6 * s, side + 12 * s, side + 12 * s, Rgba(0, 0, 0, 0.7f));
        paint.flush({false, false});
        items_->draw(x0, y0, side, side, app.width(), app.height()); // one texture, any R
        paint.begin2D(app.width(), app.height());
        const PlacedPanel key = app.panel("legend");
        LegendStyle legend;
        legend.x = key.rect.x + 10 * key.scale, legend.y = key.rect.y + 50 * key.scale,
        legend.width = 32 * key.scale, legend.height = 380 * key.scale;
        legend.textSize = 26 * key.scale;
        drawLegend(paint, app.text(), scale_, "Fᵢⱼ", legend,
                   [&](double v) { return app.number(v, 2); });
        paint.flush({false, false});
        for (size_t k = 0; k < caption.size(); ++k)
            text.add(caption[k], at.rect.x, at.rect.y + text.ascent(ts) + double(k) * lh, ts,
                     Rgba(0.9f, 0.9f, 0.9f));
    }

    void values(const App&, std::vector<std::pair<std::string, double>>& v) const override {
        v.push_back({"resolution", double(resolution_)});
        v.push_back({"sum", sum_});
        v.push_back({"largest", largest_});
        for (size_t j = 0; j < row_.size(); ++j) {
            std::string name(1, 'F'); // (GCC 12's -Wrestrict misreads "F" + to_string)
            name += std::to_string(j);
            v.push_back({name, row_[j]});
        }
    }

    void overlay(App& app, Overlay& o) override {
        auto fixed4 = [&](double v) { // four decimals, so that 1 − Σ, F and its error line up
            std::string t = std::to_string(std::round(v * 1e4) / 1e4).substr(0, v < 0 ? 7 : 6);
            if (app.language() == Language::fr) std::replace(t.begin(), t.end(), '.', ',');
            return t;
        };
        o.formula(app.tr("Fᵢⱼ = Σ ΔF des cellules où le tampon d’identifiants vaut j",
                         "Fᵢⱼ = Σ ΔF over the cells whose item is j"));
        o.value(
            app.tr("patch i = ", "patch i = ") + std::to_string(patch_) + " (" +
            app.surfaceName(scene_.surfaces[size_t(mesh_.patches[size_t(patch_)].surface)].name) +
            ")   R = " + std::to_string(resolution_));
        o.value(app.tr("Σⱼ Fᵢⱼ = ", "Σⱼ Fᵢⱼ = ") + app.number(sum_, 4) +
                app.tr("    1 − Σ = ", "    1 − Σ = ") + fixed4(1 - sum_));
        o.value(app.tr("F(dAᵢ→ouverture) avec occultation, Monte-Carlo : ",
                       "F(dAᵢ→opening) with occlusion, Monte Carlo: ") +
                fixed4(opening_.value) + " ± " + fixed4(opening_.standardError) +
                app.tr("    sans occultation (Lambert) : ", "    unoccluded (Lambert): ") +
                fixed4(unoccludedOpening_));
        o.note(app.tr("la boîte est ouverte devant (côté caméra) : ce qui manque à 1 sort par "
                      "l’ouverture, là où les blocs ne la cachent pas",
                      "the box is open at the front (the camera's side): what Σ lacks leaves "
                      "through the opening, where the blocks do not hide it"));
        o.value(app.tr("le plus grand : Fᵢⱼ = ", "largest: Fᵢⱼ = ") + app.number(largest_, 3) +
                app.tr("    éléments : ", "    elements: ") +
                app.count(long(mesh_.elements.size())));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<left> <right>", "patch précédent / suivant", "previous / next patch"},
                {"<click>", "choisir le patch sous la souris", "pick the patch under the mouse"},
                {"+ -", "résolution R", "resolution R"}};
    }

  private:
    Shooter patchShooter() const {
        const Patch& p = mesh_.patches[size_t(patch_)];
        return Shooter{p.polygon, 1, p.elements};
    }

    // The row again after a key or a click: from R = 256 up (a second or more) the shell shows
    // the picture with a progress line first
    void recompute(App& app) {
        if (resolution_ < 256) return update();
        app.work(app.tr("calcul en cours… hémicube R = ", "computing… hemicube R = ") +
                     std::to_string(resolution_),
                 [this] { update(); });
    }

    void update() {
        HemicubeSettings settings;
        settings.resolution = resolution_;
        hemicube_ = std::make_unique<HemicubeRenderer>(mesh_, settings);
        HemicubeRow rowMaker(*hemicube_);
        const Shooter shooter = patchShooter();
        rowMaker.computeRow(shooter, row_);
        showItems();
        sum_ = std::accumulate(row_.begin(), row_.end(), 0.0);
        largest_ = *std::max_element(row_.begin(), row_.end());
        // The open front of the box. Like with like: the hemicube sees from the centre of i with
        // the blocks in the way, so the reference is F(dAi→opening) with occlusion, by rays
        // from that point against every polygon of the scene (its standard error shown);
        // Lambert's formula without occlusion is shown beside it.
        Bounds b = display_->bounds();
        Polygon opening = makeRectangle({b.centre().x, b.centre().y, b.lo.z}, {1, 0, 0}, {0, 1, 0},
                                        b.hi.x - b.lo.x, b.hi.y - b.lo.y);
        const point3 at = shooter.polygon.centroid;
        unoccludedOpening_ = pointToPolygon(at, shooter.polygon.normal, opening.vertices);
        std::vector<Polygon> polygons{opening};
        for (const Surface& surface : scene_.surfaces)
            polygons.insert(polygons.end(), surface.polygons.begin(), surface.polygons.end());
        opening_ = monteCarloPointToArea(at, shooter.polygon.normal, 0, polygons, {openingRays, 1});
        std::vector<Rgb> values;
        for (double f : row_) values.push_back(Rgb(f));
        display_->setElementValues(values);
        // Three decades below the largest factor, whatever the smallest: the smallest entries
        // belong to elements seen through a cell or two (one cell at R = 64 carries 1e-4 to
        // 3e-4), which the rasteriser's sub-pixel ties decide, so a scale fitted to them would
        // change with the GPU.
        scale_ = fitScale(row_);
        scale_.lo = scale_.hi * 1e-3;
    }

    // The item buffer as a picture, one pixel a cell (rows bottom first in the buffer); a cell
    // that sees nothing is dark
    void showItems() {
        const auto& items = hemicube_->items();
        const int n = hemicube_->hemicube().imageSize();
        Image8 image(n, n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const uint32_t id = items[size_t(n - 1 - y) * size_t(n) + size_t(x)];
                const Rgba c = id ? itemColour(id) : Rgba(0, 0, 0);
                std::uint8_t* px = image.at(x, y);
                px[0] = std::uint8_t(std::lround(255 * c.r));
                px[1] = std::uint8_t(std::lround(255 * c.g));
                px[2] = std::uint8_t(std::lround(255 * c.b));
                px[3] = 255;
            }
        if (!items_) items_ = std::make_unique<ImageQuad>();
        items_->set(image);
    }

    Scene scene_;
    Mesh mesh_;
    std::vector<Polygon> elements_;
    std::unique_ptr<SceneRenderer> display_;
    std::unique_ptr<HemicubeRenderer> hemicube_;
    std::unique_ptr<ImageQuad> items_; // the item buffer, unfolded
    std::vector<double> row_;
    int patch_ = 0, resolution_ = 64;
    double sum_ = 0, largest_ = 0, unoccludedOpening_ = 0;
    MonteCarloEstimate opening_;
    ColourScale scale_;
};

} // namespace

RAD_DEMO_MAIN(HemicubeRowDemo)
