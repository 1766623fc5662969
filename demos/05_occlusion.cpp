// Step 5 — occlusion: the Z-buffer item buffer.
//
// In the library: gl/hemicube_renderer.h (HemicubeRenderer::render: the Z-buffered item
// buffer; HemicubeDraw::only draws j alone).
//
// An occluder lies between dAi and patch j. Projecting j alone onto the hemicube (stage 1)
// ignores it and overestimates F(dAi→Aj). The fix (stage 2, space): draw the whole scene into
// each face with the Z-buffer, every patch in its own colour (an item buffer); each cell keeps
// the nearest patch seen through it, so the occluder's cells win and j gets only what it
// really sees. The overlay shows both estimates and the exact value with occlusion (Lambert's
// formula for j minus the part of j in the occluder's shadow, exact for parallel planes).
//
// Keys: space projection alone / Z-buffer, ← → ↑ ↓ move the occluder, + / - resolution R,
// u fold / unfold; and the shell's keys (h lists them).
#include "core/formfactors/lambert.h"
#include "core/geometry/polygon_shapes.h"
#include "gl/hemicube_renderer.h"
#include "gl/hemicube_view.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace rad;

const Rgba jColour{0.98f, 0.62f, 0.22f}, occluderColour{0.62f, 0.64f, 0.7f}, white{1, 1, 1};

class OcclusionDemo : public Demo {
  public:
    int courseStep() const override { return 5; }
    std::string code() const override {
        return "common/gl/hemicube_renderer.h — HemicubeRenderer::render()";
    }

    void reset(App& app) override {
        zBuffer_ = false;
        unfolded_ = false;
        resolution_ = 128; // aliasing about 2 % here, beside the occluder's 38 % (at 32: 18 %)
        occluderCentre_ = {0.1, 0.85, 0.05};
        app.camera() = Camera{{2.0, 1.45, 2.4}, {-0.65, 0.5, 0.2}, {0, 1, 0}, 40};
        update();
    }

    void step(App& app) override {
        zBuffer_ = !zBuffer_;
        recompute(app);
    }

    bool key(App& app, int k) override {
        bool changed = true;
        if (k == key::left || k == key::right)
            occluderCentre_.x += k == key::right ? 0.05 : -0.05;
        else if (k == key::up || k == key::down)
            occluderCentre_.z += k == key::down ? 0.05 : -0.05;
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
        Bounds box{{-0.45, 0, -0.45}, {0.45, 0.45, 0.45}}; // the hemicube, j, the occluder
        for (const Polygon* p : {&j_, &occluder_})
            for (const point3& v : p->vertices) box.add(v);
        return box;
    }

    void draw(App& app) override {
        Painter& paint = app.painter();
        paint.begin3D(app.clipFromWorld(Bounds{{-2, 0, -2}, {2, 2, 2}}), app.width(), app.height());
        // The item buffer: j's cells orange, the occluder's grey, nothing dark.
        const Hemicube& cube = renderer_->hemicube();
        const auto& items = renderer_->items();
        HemicubeView view;
        view.unfolded = unfolded_;
        view.size = 0.45;
        drawHemicubeCells(paint, cube, frame_, view, [&](HemicubeFace f, int i, int j) {
            uint32_t id = items[cube.cellIndex(f, i, j)];
            return id == 1 ? jColour : id == 2 ? occluderColour : Rgba(0.22f, 0.26f, 0.34f);
        });
        paint.polygon(j_.vertices, jColour.withAlpha(0.85f));
        paint.polygon(occluder_.vertices, occluderColour.withAlpha(0.9f));
        paint.flush();
        paint.outline(j_.vertices, white, 2);
        paint.outline(occluder_.vertices, white, 2);
        for (const point3& v : j_.vertices)
            paint.line(frame_.origin, v, white.withAlpha(0.45f), 1.5);
        paint.point(frame_.origin, white, 10);
        paint.flush();
        app.label(j_.vertices[2] + vec3(0.1, 0.08, 0), "j", white, 44);
        app.label(occluder_.vertices[2] + vec3(0.15, 0.05, 0), app.tr("obstacle", "occluder"),
                  white, 32);
    }

    void overlay(App& app, Overlay& o) override {
        o.formula(zBuffer_ ? app.tr("Z-buffer : chaque cellule garde le patch le plus proche",
                                    "Z-buffer: each cell keeps the nearest patch")
                           : app.tr("projection de j seul : l’obstacle est ignoré",
                                    "j projected alone: the occluder is ignored"));
        auto error = [&](double v) { // against the exact value with occlusion
            return " (" + std::string(v >= exact_ ? "+" : "") +
                   app.number(100 * (v / exact_ - 1), 2) + " %)";
        };
        o.value(app.tr("projection seule : ", "projection alone: ") + app.number(alone_, 4) +
                error(alone_) + app.tr("    Z-buffer : ", "    Z-buffer: ") +
                app.number(zbuffer_, 4) + error(zbuffer_));
        o.value(app.tr("exact avec occultation : ", "exact with occlusion: ") +
                app.number(exact_, 4) + app.tr("    sans : ", "    without: ") +
                app.number(unoccluded_, 4));
        o.value("R = " + std::to_string(resolution_) +
                app.tr("   (écart du Z-buffer : les cellules, il diminue avec R)",
                       "   (the Z-buffer's error: the cells, it falls with R)"));
        o.note(
            app.tr("limite : un obstacle plus fin qu’une cellule peut ne couvrir aucun centre de "
                   "cellule, et son ombre disparaît",
                   "a drawback: an occluder thinner than a cell may cover no cell centre, and "
                   "its shadow vanishes"));
        o.note(app.tr(zBuffer_ ? "espace : revenir à la projection seule"
                               : "espace : dessiner la scène avec le Z-buffer",
                      zBuffer_ ? "space: back to the projection alone"
                               : "space: draw the scene with the Z-buffer"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<left> <right> <up> <down>", "déplacer l’obstacle", "move the occluder"},
                {"+ -", "résolution R", "resolution R"},
                {"u", "déplier / replier l’hémicube", "unfold / fold the hemicube"},
                {"<space>", "Z-buffer : la scène entière / la projection seule",
                 "Z-buffer: the whole scene / the projection alone"}};
    }

  private:
    void update() {
        frame_ = tangentFrame({0, 0, 0}, {0, 1, 0});
        j_ = makeSquare({0, 1.2, 0}, {1, 0, 0}, {0, 0, 1}, 1.0);             // faces down
        occluder_ = makeSquare(occluderCentre_, {1, 0, 0}, {0, 0, 1}, 0.35); // parallel to j
        Polygon floor =
            makeSquare({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 2.5); // keeps dAi inside the bounds
        HemicubeSettings settings;
        settings.resolution = resolution_;
        renderer_ = std::make_unique<HemicubeRenderer>(std::vector<Polygon>{j_, occluder_, floor},
                                                       settings);
        std::vector<double> row(3, 0.0);
        renderer_->render(frame_.origin, frame_.n, HemicubeDraw{{}, {0}, true}); // j alone
        renderer_->addRow(1.0, row);
        alone_ = row[0];
        row.assign(3, 0.0);
        renderer_->render(frame_.origin, frame_.n); // the whole scene, Z-buffered
        renderer_->addRow(1.0, row);
        zbuffer_ = row[0];
        if (!zBuffer_)
            renderer_->render(frame_.origin, frame_.n, HemicubeDraw{{}, {0}, true}); // shown
        // Exact: j minus the occluder's shadow on j's plane (central projection from dAi), clipped
        // to j.
        unoccluded_ = pointToPolygon(frame_.origin, frame_.n, j_.vertices);
        double scale = j_.centroid.y / occluder_.centroid.y;
        std::vector<point3> shadow;
        for (const point3& v : occluder_.vertices)
            shadow.push_back(frame_.origin + (v - frame_.origin) * scale);
        for (size_t k = 0; k < j_.vertices.size();
             ++k) { // keep the part inside j: one half-space per edge
            const point3 &a = j_.vertices[k], &b = j_.vertices[(k + 1) % j_.vertices.size()];
            shadow = clipToHalfSpace(shadow, a, glm::cross(j_.normal, b - a));
        }
        exact_ = unoccluded_ -
                 (shadow.size() >= 3 ? pointToPolygon(frame_.origin, frame_.n, shadow) : 0.0);
    }

    bool zBuffer_ = false, unfolded_ = false;
    int resolution_ = 128;
    point3 occluderCentre_{0, 0.6, 0};
    double alone_ = 0, zbuffer_ = 0, exact_ = 0, unoccluded_ = 0;
    TangentFrame frame_;
    Polygon j_, occluder_;
    std::unique_ptr<HemicubeRenderer> renderer_;
};

} // namespace

RAD_DEMO_MAIN(OcclusionDemo)
