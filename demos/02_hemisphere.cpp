// Step 2 — projection on the hemisphere (Nusselt's analogue).
//
// In the library: core/formfactors/hemisphere.h (projectNusselt: the projection and its exact
// area; nusseltGridEstimate: the count of the grid's cells).
//
// The unit hemisphere sits on the receiving point dAi. Patch j is projected onto it (the
// orange cap: the directions in which dAi sees j), then that cap is dropped straight down onto
// the base disk. The form factor is the area of the shadow on the disk divided by the disk's
// area π: F(dAi→Aj) = A_disk / π. The projection counts every direction once, weighted by its
// cosine, which is what the cos θi cos θj / (π r²) kernel does. The course's way to measure the
// shadow is a grid on the disk: the cells it covers, times their area, over π; `+` / `-`
// refine or coarsen it and the estimate approaches the exact value. Costly (a projection per
// patch) and blind to occlusion: steps 3 to 5 replace the sphere by a cube and the Z-buffer.
//
// Keys: space the next stage (hemisphere, disk, grid), ← → ↑ ↓ move j, a / z tilt j,
// + / - grid resolution; and the shell's keys (h lists them).
#include "core/formfactors/hemisphere.h"
#include "core/formfactors/lambert.h"
#include "core/geometry/polygon_shapes.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace rad;

const Rgba jColour{0.98f, 0.62f, 0.22f}, sphereColour{0.55f, 0.7f, 0.95f}, white{1, 1, 1};

// Is the 2D point inside the convex loop (either orientation)?
bool insideConvex(const std::vector<vec2>& loop, const vec2& q) {
    double sign = 0;
    for (size_t k = 0; k < loop.size(); ++k) {
        vec2 a = loop[k], b = loop[(k + 1) % loop.size()];
        double c = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
        if (std::abs(c) < 1e-15) continue;
        if (sign == 0)
            sign = c;
        else if (c * sign < 0)
            return false;
    }
    return true;
}

class HemisphereDemo : public Demo {
  public:
    int courseStep() const override { return 2; }
    std::string code() const override {
        return "common/core/formfactors/hemisphere.h — projectNusselt()";
    }

    void reset(App& app) override {
        stage_ = 0;
        centre_ = {0.45, 1.25, -0.2};
        tilt_ = 20;
        grid_ = 16;
        app.camera() = Camera{{2.0, 1.7, 3.4}, {-0.55, 0.6, 0}, {0, 1, 0}, 40};
        update();
    }

    void step(App&) override { stage_ = (stage_ + 1) % 3; }

    bool key(App& app, int k) override {
        bool changed = true;
        if (k == key::left || k == key::right)
            centre_.x += k == key::right ? 0.1 : -0.1;
        else if (k == key::up || k == key::down)
            centre_.z += k == key::down ? 0.1 : -0.1;
        else if (k == 'a' || k == 'z')
            tilt_ += k == 'a' ? 10 : -10;
        else if (k == '+' || k == '-')
            changed = setBounded(grid_, k == '+' ? grid_ * 2 : grid_ / 2, 2, 256);
        else
            return false;
        if (changed) recompute(app);
        return true;
    }

    // After a key: from a 128 grid up (about a second at 256) the shell shows the picture with a
    // progress line first
    void recompute(App& app) {
        if (grid_ < 128) return update();
        app.work(app.tr("calcul en cours… grille ", "computing… grid ") + std::to_string(grid_) +
                     " × " + std::to_string(grid_),
                 [this] { update(); });
    }

    Bounds subject(const App&) const override {
        Bounds box{{-1, 0, -1}, {1, 1.35, 1}}; // the hemisphere and the normal, then j
        for (const point3& v : j_.vertices) box.add(v);
        return box;
    }

    void draw(App& app) override {
        Painter& paint = app.painter();
        Bounds box{{-1, 0, -1}, {1.6, 2, 1.2}};
        paint.begin3D(app.clipFromWorld(box), app.width(), app.height());
        auto world = [&](const vec3& local) { return frame_.toWorld(local); };
        // The base disk and, from stage 2, the grid's cells: covered ones lit.
        const int n = 72;
        std::vector<point3> disk;
        for (int k = 0; k < n; ++k)
            disk.push_back(world({std::cos(2 * pi * k / n), std::sin(2 * pi * k / n), 0}));
        paint.polygon(disk, Rgba(0.25f, 0.28f, 0.35f));
        if (stage_ == 2) {
            double c = 2.0 / grid_;
            for (int a = 0; a < grid_; ++a)
                for (int b = 0; b < grid_; ++b) {
                    vec2 q{-1 + (a + 0.5) * c, -1 + (b + 0.5) * c};
                    if (glm::dot(q, q) > 1) continue;
                    bool covered = seen_ && insideConvex(projection_.onDisk, q);
                    double x0 = -1 + a * c, y0 = -1 + b * c, e = grid_ <= 64 ? c * 0.06 : 0;
                    // The cell, cut at the disk's edge where it reaches past it.
                    std::vector<point3> cell{{x0 + e, y0 + e, 0.002},
                                             {x0 + c - e, y0 + e, 0.002},
                                             {x0 + c - e, y0 + c - e, 0.002},
                                             {x0 + e, y0 + c - e, 0.002}};
                    if (std::abs(x0 + c / 2) + c / 2 > 0.7 || std::abs(y0 + c / 2) + c / 2 > 0.7)
                        for (int k = 0; k < n && cell.size() >= 3; ++k) {
                            vec3 e0{std::cos(2 * pi * k / n), std::sin(2 * pi * k / n), 0},
                                e1{std::cos(2 * pi * (k + 1) / n), std::sin(2 * pi * (k + 1) / n),
                                   0};
                            cell = clipToHalfSpace(cell, e0, glm::cross(vec3(0, 0, 1), e1 - e0));
                        }
                    if (cell.size() < 3) continue;
                    for (point3& v : cell) v = world(v);
                    paint.polygon(cell, covered ? jColour : Rgba(0.35f, 0.4f, 0.5f));
                }
        }
        paint.polygon(j_.vertices, jColour.withAlpha(0.9f));
        paint.flush();
        paint.outline(disk, white, 2);
        paint.outline(j_.vertices, white, 2);
        // The hemisphere: meridians and parallels.
        for (int m = 0; m < 12; ++m) {
            std::vector<point3> arc;
            for (int k = 0; k <= 24; ++k) {
                double t = pi / 2 * k / 24, ph = 2 * pi * m / 12;
                arc.push_back(
                    world({std::cos(t) * std::cos(ph), std::cos(t) * std::sin(ph), std::sin(t)}));
            }
            for (size_t k = 0; k + 1 < arc.size(); ++k)
                paint.line(arc[k], arc[k + 1], sphereColour.withAlpha(0.45f), 1.5);
        }
        for (double z : {0.25, 0.5, 0.75}) {
            double r = std::sqrt(1 - z * z);
            for (int k = 0; k < n; ++k)
                paint.line(world({r * std::cos(2 * pi * k / n), r * std::sin(2 * pi * k / n), z}),
                           world({r * std::cos(2 * pi * (k + 1) / n),
                                  r * std::sin(2 * pi * (k + 1) / n), z}),
                           sphereColour.withAlpha(0.45f), 1.5);
        }
        // The projection on the hemisphere, rays from dAi to j's corners, then the drop to the
        // disk.
        const auto& cap = projection_.onHemisphere;
        std::vector<point3> capWorld, shadow;
        for (const vec3& q : cap) capWorld.push_back(world(q));
        for (const vec2& q : projection_.onDisk) shadow.push_back(world({q.x, q.y, 0.004}));
        for (const point3& v : j_.vertices)
            paint.line(frame_.origin, v, white.withAlpha(0.6f), 1.5);
        paint.outline(capWorld, jColour, 4);
        if (stage_ >= 1) {
            for (size_t k = 0; k < cap.size(); k += std::max<size_t>(1, cap.size() / 16))
                paint.line(world(cap[k]), world({cap[k].x, cap[k].y, 0}), jColour.withAlpha(0.7f),
                           1.5);
            paint.outline(shadow, Rgba(1, 0.85f, 0.4f), 4);
        }
        paint.arrow(frame_.origin, world({0, 0, 1.35}), white, 3);
        paint.point(frame_.origin, white, 10);
        paint.flush();
        app.label(world({0.15, 0.0, 1.15}), "n", white, 32);
        app.label(j_.vertices[2] + vec3(0.12, 0.08, 0), "j", white, 44);
        app.label(frame_.origin + vec3(0.25, -0.08, 0.25), "dAᵢ", white, 32);
    }

    void overlay(App& app, Overlay& o) override {
        o.formula(app.tr("F(dAᵢ→Aⱼ) = aire de la projection sur le disque / π",
                         "F(dAᵢ→Aⱼ) = area of the projection on the disk / π"));
        if (stage_ >= 1) // the projection on the disk is the answer: shown once it is drawn
            o.value(app.tr("aire projetée / π = ", "projected area / π = ") +
                    app.number(projection_.formFactor, 5) +
                    app.tr("    exact (Lambert) : ", "    exact (Lambert): ") +
                    app.number(exact_, 5));
        if (stage_ == 2)
            o.value(app.tr("grille ", "grid ") + std::to_string(grid_) + "×" +
                    std::to_string(grid_) + app.tr(" : estimation ", ": estimate ") +
                    app.number(gridEstimate_, 4) + app.tr("    erreur ", "    error ") +
                    (exact_ > 0 ? app.number(100 * (gridEstimate_ - exact_) / exact_, 2) + " %"
                                : app.tr("— (F = 0)", "— (F = 0)")));
        if (!seen_)
            o.value(!facing_ ? app.tr("j tourne le dos à dAᵢ (cos θⱼ < 0) : dAᵢ n’en voit que "
                                      "l’arrière, qui n’émet rien vers lui, donc F = 0",
                                      "j turns its back to dAᵢ (cos θⱼ < 0): dAᵢ sees only its "
                                      "back, which sends nothing to it, so F = 0")
                             : app.tr("j est sous le plan de dAᵢ (cos θᵢ < 0) : F = 0",
                                      "j is below dAᵢ's plane (cos θᵢ < 0): F = 0"));
        const char* next[3][2] = {
            {"espace : projeter sur le disque", "space: drop onto the disk"},
            {"espace : compter sur une grille", "space: count on a grid"},
            {"+ / - : grille plus fine / plus grossière", "+ / -: finer / coarser grid"}};
        o.note(app.tr(next[stage_][0], next[stage_][1]));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<space>", "étape suivante : hémisphère, disque, grille",
                 "next stage: hemisphere, disk, grid"},
                {"<left> <right> <up> <down>", "déplacer j", "move j"},
                {"a z", "incliner j", "tilt j"},
                {"+ -", "grille plus fine / plus grossière", "finer / coarser grid"}};
    }

  private:
    void update() {
        // dAi at the origin facing up (+y); j above, facing down and tilted about x.
        frame_ = tangentFrame({0, 0, 0}, {0, 1, 0});
        double t = tilt_ * pi / 180;
        j_ = makeSquare(centre_, {1, 0, 0}, {0, std::sin(t), std::cos(t)}, 0.8);
        // dAi sees j's front only when it lies on the side j's normal points to, and above
        // dAi's plane; otherwise nothing of j is seen from dAi: F = 0, no projection.
        facing_ = glm::dot(j_.normal, frame_.origin - j_.centroid) > 1e-9;
        bool above = false;
        for (const point3& v : j_.vertices)
            above = above || glm::dot(v - frame_.origin, frame_.n) > 1e-9;
        seen_ = facing_ && above;
        if (!seen_) {
            projection_ = {};
            exact_ = gridEstimate_ = 0;
            return;
        }
        projection_ = projectNusselt(frame_, j_.vertices, 24);
        exact_ = pointToPolygon(frame_.origin, frame_.n, j_.vertices);
        gridEstimate_ = nusseltGridEstimate(frame_, j_.vertices, grid_);
    }

    int stage_ = 0, grid_ = 16;
    point3 centre_{0, 1, 0};
    double tilt_ = 0, exact_ = 0, gridEstimate_ = 0;
    bool facing_ = true, seen_ = true; // j turns its front to dAi; some of j is above dAi's plane
    TangentFrame frame_;
    Polygon j_;
    NusseltProjection projection_;
};

} // namespace

RAD_DEMO_MAIN(HemisphereDemo)
