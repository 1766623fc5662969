// Step 1 — the form factor between two surfaces.
//
// In the library: core/formfactors/lambert.h (pointToPolygon: F(dAi→Aj)); in the same folder,
// formfactor_analytic.h (areaToAreaUnoccluded: Fij) and montecarlo.h (monteCarloAreaToArea: H).
//
// Two square patches, i on the floor and j above it, each with its normal. A sample pair of
// points shows what the differential form factor depends on: the distance r and the angles θi,
// θj between each normal and the segment joining the points:
//     dF(dAi→dAj) = cos θi cos θj / (π r²) · H · dAj
// The patch-to-patch factor Fij averages that over both areas (a quadruple integral). The
// course's first approximation takes the value from the centre of i, F(dAi→Aj) (exact by
// Lambert's contour formula); the overlay shows both and the error of the approximation, which
// grows as the patches come close. With the occluder on, the visibility H matters: sample rays
// from i to j are drawn green (H = 1) or red (H = 0) and a Monte-Carlo estimate counts them.
//
// Keys: ← → move j sideways, ↑ ↓ move j up / down, a / z tilt j, o occluder on / off,
// + / - more / fewer sample rays, space a new sample pair; and the shell's keys (h lists them).
#include "core/base/stopwatch.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/lambert.h"
#include "core/formfactors/montecarlo.h"
#include "core/geometry/polygon_shapes.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace rad;

constexpr long long raysPerSlice = 65536; // one slice of the Monte-Carlo estimate, a few ms
constexpr double maxTilt = 70;            // degrees

// The lowest height at which j, tilted by `tilt` degrees about its x axis, has all of i in front
// of it (and is above i's plane): h cos t > (1/2) |sin t|, plus a margin. Lower, part of i would
// see j's back (cos θj < 0, H = 0) and the formulas for a pair facing each other would not hold.
double lowestHeight(double tilt) {
    return 0.5 * std::tan(std::abs(tilt) * pi / 180) + 0.05;
}

class FormFactorDemo : public Demo {
  public:
    int courseStep() const override { return 1; }
    std::string code() const override {
        return "common/core/formfactors/lambert.h — pointToPolygon()";
    }

    void reset(App& app) override {
        app.animate(false);
        offset_ = {0, 0};
        height_ = 1.0;
        tilt_ = 0;
        occluder_ = false;
        requested_ = 4096;
        raised_ = false;
        seed_ = 1;
        app.camera() =
            Camera{{2.2, 1.5, 3.1}, {-0.45, 0.72, 0.1}, {0, 1, 0}, 40}; // scene right of the text
        update(app);
    }

    void step(App& app) override {
        ++seed_;
        update(app);
    }

    bool key(App& app, int k) override {
        bool changed = true;
        if (k == key::left || k == key::right)
            offset_.x += k == key::right ? 0.1 : -0.1;
        else if (k == key::up || k == key::down)
            changed = setBounded(height_, height_ + (k == key::up ? 0.1 : -0.1),
                                 lowestHeight(tilt_), std::numeric_limits<double>::max());
        else if (k == 'a' || k == 'z') {
            changed = setBounded(tilt_, tilt_ + (k == 'a' ? 10 : -10), -maxTilt, maxTilt);
            raised_ = height_ < lowestHeight(tilt_); // j rises to keep i in front of it
            height_ = std::max(height_, lowestHeight(tilt_));
        } else if (k == 'o')
            occluder_ = !occluder_;
        else if (k == '+' || k == '-')
            changed = setBounded(requested_, k == '+' ? requested_ * 4 : requested_ / 4, 256LL,
                                 1048576LL);
        else
            return false;
        if (changed) update(app);
        return true;
    }

    bool cancel(App& app) override { // Esc: keep the rays cast so far
        if (done_ >= rays_) return false;
        cancelled_ = true, rays_ = done_;
        app.animate(false);
        return true;
    }

    Bounds subject(const App&) const override {
        Bounds box; // the two patches and their normals
        for (const Polygon* p : {&i_, &j_})
            for (const point3& v : p->vertices) box.add(v), box.add(v + p->normal * 0.45);
        return box;
    }

    void draw(App& app) override {
        if (done_ < rays_) { // the Monte-Carlo estimate, a slice per frame
            const Stopwatch clock;
            while (done_ < rays_ && clock.seconds() < 0.03) castSlice();
            app.animate(done_ < rays_);
        }
        Bounds box;
        for (const Polygon* p : {&i_, &j_})
            for (const point3& v : p->vertices) box.add(v);
        Painter& paint = app.painter();
        paint.begin3D(app.clipFromWorld(box), app.width(), app.height());
        const Rgba iColour{0.30f, 0.55f, 0.95f}, jColour{0.98f, 0.62f, 0.22f}, white{1, 1, 1};
        for (const Polygon* p : {&i_, &j_, &occluderPolygon_}) {
            if (p == &occluderPolygon_ && !occluder_) continue;
            paint.outline(p->vertices, white, 2);
        }
        // The sample rays, with their visibility H.
        if (occluder_)
            for (size_t k = 0; k < samples_.size(); ++k)
                paint.line(samples_[k].first, samples_[k].second,
                           visible_[k] ? Rgba(0.3f, 0.9f, 0.4f, 0.8f)
                                       : Rgba(1.0f, 0.3f, 0.25f, 0.9f),
                           1.5);
        // The normals, and the sample pair with r, θi, θj.
        paint.arrow(i_.centroid, i_.centroid + i_.normal * 0.45, iColour, 3);
        paint.arrow(j_.centroid, j_.centroid + j_.normal * 0.45, jColour, 3);
        paint.line(xi_, xj_, white, 3);
        paint.arrow(xi_, xi_ + i_.normal * 0.3, white, 2);
        paint.arrow(xj_, xj_ + j_.normal * 0.3, white, 2);
        paint.point(xi_, white, 10);
        paint.point(xj_, white, 10);
        paint.flush();
        // The patches, translucent over the lines so that nothing hides the pair.
        paint.polygon(i_.vertices, iColour.withAlpha(0.7f));
        paint.polygon(j_.vertices, jColour.withAlpha(0.7f));
        if (occluder_) paint.polygon(occluderPolygon_.vertices, Rgba(0.6f, 0.6f, 0.62f, 0.8f));
        paint.flush({true, false});
        app.label(i_.vertices[1] + vec3(0.1, 0, 0.1), "i", white, 44);
        app.label(j_.vertices[2] + vec3(0.1, 0.1, 0), "j", white, 44);
        app.label(0.5 * (xi_ + xj_) + vec3(0.08, 0, 0), "r", white, 32);
        app.label(xi_ + i_.normal * 0.38 + vec3(0.1, 0, 0), "θᵢ", white, 32);
        app.label(xj_ + j_.normal * 0.38 + vec3(0.1, 0, 0), "θⱼ", white, 32);
    }

    void overlay(App& app, Overlay& o) override {
        auto deg = [&](double c) {
            return app.number(std::acos(std::clamp(c, -1.0, 1.0)) * 180 / pi, 3) + "°";
        };
        o.formula("dF(dAᵢ→dAⱼ) = cos θᵢ cos θⱼ / (π r²) · H · dAⱼ");
        o.value("r = " + app.number(r_, 3) + "    θᵢ = " + deg(cosI_) + "    θⱼ = " + deg(cosJ_) +
                "    H = " + (pairVisible_ ? "1" : "0"));
        o.formula("Fᵢⱼ = (1/Aᵢ) ∫∫ cos θᵢ cos θⱼ / (π r²) · H dAⱼ dAᵢ");
        o.value(app.tr("Fᵢⱼ (surface à surface, sans obstacle) = ",
                       "Fᵢⱼ (area to area, unoccluded) = ") +
                app.number(area_, 4));
        o.value(app.tr("F(dAᵢ→Aⱼ) depuis le centre de i (Lambert) = ",
                       "F(dAᵢ→Aⱼ) from the centre of i (Lambert) = ") +
                app.number(point_, 4));
        o.value(app.tr("erreur de l’approximation Fᵢⱼ ≈ F(dAᵢ→Aⱼ) : ",
                       "error of the approximation Fᵢⱼ ≈ F(dAᵢ→Aⱼ): ") +
                app.number(100 * (point_ - area_) / area_, 3) + " %");
        if (occluder_ && done_ < rays_)
            o.value(app.tr("Monte-Carlo en cours : ", "Monte Carlo running: ") +
                    std::to_string(100 * done_ / rays_) +
                    app.tr(" % des rayons (Échap : arrêter)", " % of the rays (Esc: stop)"));
        else if (occluder_ && done_ > 0)
            o.value(app.tr("avec l’obstacle, Monte-Carlo (", "with the occluder, Monte Carlo (") +
                    app.count(long(done_)) + app.tr(" rayons) : Fᵢⱼ ≈ ", " rays): Fᵢⱼ ≈ ") +
                    app.number(double(hits_) / double(done_), 3) + " ± " +
                    app.number(std::sqrt(double(hits_) * double(done_ - hits_)) / double(done_) /
                                   std::sqrt(double(done_)),
                               2) +
                    (cancelled_ ? app.tr(" (arrêté)", " (stopped)") : ""));
        o.note(app.tr("hauteur de j : ", "height of j: ") + app.number(height_, 2) +
               app.tr("    inclinaison : ", "    tilt: ") + app.number(tilt_, 3) + "°" +
               (raised_ ? app.tr("  (j monté : i reste devant j)", "  (j raised: i stays in front)")
                        : ""));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<left> <right>", "déplacer j latéralement", "move j sideways"},
                {"<up> <down>", "monter / descendre j", "move j up / down"},
                {"a z", "incliner j", "tilt j"},
                {"o", "obstacle entre i et j", "occluder between i and j"},
                {"+ -", "plus / moins de rayons", "more / fewer rays"},
                {"<space>", "une autre paire de points (r, θᵢ, θⱼ)",
                 "another pair of sample points (r, θᵢ, θⱼ)"}};
    }

  private:
    void update(App& app) {
        // Patch i on the floor, facing up; patch j above it, facing down, moved and tilted.
        i_ = makeSquare({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 1.0);
        double t = tilt_ * pi / 180;
        vec3 a{1, 0, 0}, b{0, std::sin(t), std::cos(t)};
        j_ = makeSquare({offset_.x, height_, offset_.y}, a, b, 1.0);
        occluderPolygon_ =
            makeSquare({offset_.x / 2, height_ / 2, 0.1}, {0, 0, 1}, {1, 0, 0}, 0.45);
        point_ = pointToPolygon(i_.centroid, i_.normal, j_.vertices);
        area_ = areaToAreaUnoccluded(i_, j_);
        // Uniform sample pairs (xi on i, xj on j): the first is the pair shown.
        std::mt19937_64 rng(seed_);
        auto u = [&] { return double(rng() >> 11) * 0x1.0p-53; };
        auto sample = [&](const Polygon& p) {
            vec3 e1 = p.vertices[1] - p.vertices[0], e2 = p.vertices[3] - p.vertices[0];
            // Two draws in a fixed order (in one expression, their order would be the
            // compiler's: GCC and clang differ, and the web build would sample other points)
            const double along2 = u(), along1 = u();
            return p.vertices[0] + e1 * along1 + e2 * along2;
        };
        // The pairs drawn (64 of them), each with its visibility H.
        samples_.clear();
        visible_.clear();
        for (int k = 0; k < 64; ++k) {
            point3 a0 = sample(i_), b0 = sample(j_);
            samples_.emplace_back(a0, b0);
            visible_.push_back(!occluder_ || !segmentCrossesPolygon(a0, b0, occluderPolygon_));
        }
        // The Monte-Carlo estimate of Fij with the occluder (core/montecarlo: rays from i, first
        // hit), started here and cast in slices between frames (at once offscreen).
        hits_ = done_ = 0;
        cancelled_ = false;
        rays_ = requested_;
        if (!occluder_) rays_ = 0; // shown only with the occluder
        while (app.offscreen() && done_ < rays_) castSlice();
        app.animate(done_ < rays_);
        xi_ = samples_[0].first, xj_ = samples_[0].second;
        pairVisible_ = visible_[0];
        vec3 d = xj_ - xi_;
        r_ = glm::length(d);
        cosI_ = glm::dot(i_.normal, d) / r_;
        cosJ_ = -glm::dot(j_.normal, d) / r_;
    }

    void castSlice() {
        const long long n = std::min(raysPerSlice, rays_ - done_);
        const std::vector<Polygon> scene{i_, j_, occluderPolygon_};
        const uint64_t seed = seed_ * 1000003 + uint64_t(done_ / raysPerSlice);
        hits_ += std::llround(monteCarloAreaToArea(i_, 0, 1, scene, {n, seed}).value * double(n));
        done_ += n;
    }

    vec2 offset_{0, 0};
    double height_ = 1, tilt_ = 0;
    bool occluder_ = false;
    long long requested_ = 4096, rays_ = 0, done_ = 0, hits_ = 0; // rays asked, cast, on j
    bool cancelled_ = false, raised_ = false;
    uint64_t seed_ = 1;
    Polygon i_, j_, occluderPolygon_;
    double point_ = 0, area_ = 0, r_ = 0, cosI_ = 0, cosJ_ = 0;
    point3 xi_, xj_;
    bool pairVisible_ = true;
    std::vector<std::pair<point3, point3>> samples_;
    std::vector<bool> visible_;
};

} // namespace

RAD_DEMO_MAIN(FormFactorDemo)
