// Step 12 — hierarchical radiosity, with clustering.
//
// In the library: core/solvers/hierarchical.h (HierarchicalSolver: the trees, the links, the
// oracle, gather and push-pull; leafMesh for the display), core/geometry/ray_caster.h (the
// visibility rays).
//
// Each polygon of the Cornell box is the root of a quadtree; light travels along links between
// nodes of any two trees, each link at the coarsest level where the power it carries (and what
// it may get wrong) stays below ε of the emitted power. The leaves are the elements drawn: fine
// along the shadows and the corners, coarse elsewhere. The highlighted element shows the links
// it gathers through, its own and its ancestors' (one colour per level of the receiving node):
// coarse links to far surfaces, fine ones near shadow boundaries. Click another element to see
// its links. It opens after the first sweep (the direct light only); `space` is one sweep more
// (gather over every link, then push-pull in each tree); when the sweeps have converged, the
// links are judged again with the new radiosities. The plot is the residual of each sweep; the
// counts compare the links with the n² of a full matrix.
//
// Keys: space one sweep, Enter solve to the end, + / - ε (solved again), c clustering on / off
// (solved again), w mesh; and the shell's keys (h lists them).
#include "core/geometry/ray_polygon.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/hierarchical.h"
#include "gl/plot.h"
#include "gl/radiosity_display.h"
#include "shell/common/demo.h"

#include <memory>

namespace {

using namespace rad;

class HierarchicalDemo : public Demo {
  public:
    int courseStep() const override { return 12; }
    std::string code() const override {
        return "common/core/solvers/hierarchical.h — HierarchicalSolver::solve()";
    }

    void reset(App& app) override {
        app.camera() = scene_.viewCamera();
        epsilon_ = 2e-4;
        clustering_ = false;
        style_.shading = Shading::gouraud;
        style_.wireframe = true;
        style_.wireColour = Rgb(0.15);
        rebuild(false);
        solver_->iterate(); // the direct light: space shows the next bounces sweep by sweep
        upload();
    }

    void step(App& app) override {
        if (solver_->converged() && solver_->refine() == 0) {
            app.message(app.tr("Convergé, rien à raffiner à ce ε : - pour un ε plus petit.",
                               "Converged, nothing to refine at this ε: - for a smaller ε."));
            return;
        }
        solver_->iterate();
        upload();
    }

    bool key(App& app, int k) override {
        if (k == '+' || k == '-') {
            // At a bound ε stays as it is: nothing to solve again
            if (setBounded(epsilon_, k == '+' ? epsilon_ * 2 : epsilon_ / 2, 1e-6, 1e-1))
                app.work(solving(app), [this] { rebuild(true); });
        } else if (k == 'c') {
            clustering_ = !clustering_;
            app.work(solving(app), [this] { rebuild(true); });
        } else if (k == key::enter) {
            app.work(solving(app), [this] {
                solver_->solve();
                upload();
            });
        } else if (k == 'w')
            style_.wireframe = !style_.wireframe;
        else
            return false;
        return true;
    }

    bool click(App& app, int x, int y) override {
        // The leaf under the cursor: a ray from the eye through the pixel, first hit
        const App::PixelRay ray = app.rayThrough(x, y, renderer_->bounds());
        double t = 0;
        const int e = firstHit(outlines_, ray.nearPoint, ray.direction(), 0, t);
        if (e < 0) return false;
        selected_ = leaves_[size_t(e)];
        return true;
    }

    Bounds subject(const App&) const override { return renderer_->bounds(); } // the box
    void panels(App&, std::vector<PanelRequest>& p) override { p.push_back({"plot", 480, 300}); }

    void draw(App& app) override {
        const glm::dmat4 clip = app.clipFromWorld(renderer_->bounds());
        renderer_->draw(clip, style_);
        // The selected leaf and the links it gathers through, at every level above it
        Painter& paint = app.painter();
        paint.begin3D(clip, app.width(), app.height());
        const auto& nodes = solver_->nodes();
        const Rgba levels[4] = {
            {1, 0.85f, 0.2f}, {0.3f, 0.9f, 1}, {1, 0.4f, 0.9f}, {0.5f, 1, 0.4f}};
        for (int n = selected_; n >= 0; n = nodes[size_t(n)].parent) {
            const Rgba colour = levels[size_t(nodes[size_t(n)].level % 4)];
            const point3 from = nodes[size_t(n)].poly.centroid;
            for (const HierarchicalLink& l : solver_->links())
                if (l.receiver == n)
                    paint.line(from, nodes[size_t(l.source)].poly.centroid, colour.withAlpha(0.6f),
                               1.5);
        }
        if (selected_ >= 0) paint.outline(nodes[size_t(selected_)].poly.vertices, Rgba(1, 1, 1), 4);
        paint.flush({false, false});
        // The residual of each sweep
        const PlacedPanel at = app.panel("plot");
        paint.begin2D(app.width(), app.height());
        Plot plot;
        plot.title = app.tr("résidu par balayage", "residual per sweep");
        plot.xLabel = app.tr("balayages", "sweeps");
        plot.logY = true, plot.integerX = true;
        PlotSeries series;
        series.name = app.tr("hiérarchique", "hierarchical");
        const auto& history = solver_->stats().history;
        for (size_t i = 0; i < history.size(); ++i)
            if (history[i] > 0) series.points.push_back({double(i + 1), history[i]});
        plot.series.push_back(series);
        PlotFrame frame{at.rect.x, at.rect.y, at.rect.w, at.rect.h, 24 * at.scale};
        drawPlot(paint, app.text(), plot, frame, [&](double v) { return app.number(v, 2); });
        paint.flush({false, false});
    }

    void values(const App&, std::vector<std::pair<std::string, double>>& v) const override {
        const HierarchicalStats& st = solver_->stats();
        v.push_back({"leaves", double(st.leaves)});
        v.push_back({"links", double(st.links)});
        v.push_back({"cluster_links", double(st.clusterLinks)});
        v.push_back({"sweeps", double(st.iterations)});
        v.push_back({"residual", st.residual});
    }

    void overlay(App& app, Overlay& o) override {
        o.formula(
            app.tr("raffiner le lien si ρ B F A > ε × puissance émise ;  Bᵢ = Eᵢ + ρᵢ Σⱼ F V Bⱼ",
                   "refine a link if ρ B F A > ε × emitted power;  Bᵢ = Eᵢ + ρᵢ Σⱼ F V Bⱼ"));
        const HierarchicalStats& st = solver_->stats();
        const double n = double(st.leaves);
        o.value(std::to_string(st.leaves) + app.tr(" éléments, ", " elements, ") +
                std::to_string(st.links) +
                app.tr(" liens (matrice pleine : ", " links (full matrix: ") +
                app.number(n * n, 3) + ")" + app.tr(", dont ", ", of which ") +
                std::to_string(st.clusterLinks) + app.tr(" entre grappes", " with clusters"));
        if (clustering_) // what clustering changes, visible even when no cluster link is left
            o.note(app.tr("avec les grappes, le premier raffinement part d’un lien (sinon n² "
                          "paires de polygones) : ",
                          "with clusters the first refinement starts from one link (else n² "
                          "pairs of polygons): ") +
                   std::to_string(st.initialLinks) + app.tr(" liens alors", " links then") +
                   (st.clusterLinks == 0
                        ? app.tr(" ; dans une boîte si petite, ε ouvre chaque grappe jusqu’aux "
                                 "polygones (+ pour un ε plus grand)",
                                 "; in a box this small, ε opens every cluster down to the "
                                 "polygons (+ for a larger ε)")
                        : std::string()));
        o.value("ε = " + app.number(epsilon_, 2) + app.tr("   grappes : ", "   clustering: ") +
                (clustering_ ? app.tr("oui", "on") : app.tr("non", "off")) +
                app.tr("   balayages : ", "   sweeps: ") + std::to_string(st.iterations) +
                app.tr(", résidu ", ", residual ") + app.number(st.residual, 2));
        if (selected_ >= 0)
            o.note(app.tr(
                "l’élément choisi rassemble par les liens dessinés (une couleur par niveau)",
                "the chosen element gathers through the links drawn (one colour per level)"));
    }

    std::vector<KeyHelp> keys() const override {
        return {{"<space>", "un balayage (puis raffinement)", "one sweep (then refinement)"},
                {"<enter>", "résoudre jusqu’au bout", "solve to the end"},
                {"+ -", "ε plus grand / plus petit", "larger / smaller ε"},
                {"c", "grappes oui / non", "clustering on / off"},
                {"w", "maillage affiché / caché", "show / hide the mesh"},
                {"<click>", "les liens d’un élément", "an element's links"}};
    }

  private:
    // The progress line while a solve runs (up to a second or more): the shell draws it first
    std::string solving(const App& app) const {
        return app.tr("calcul en cours… ε = ", "computing… ε = ") + app.number(epsilon_, 2) +
               app.tr(", grappes ", ", clustering ") +
               (clustering_ ? app.tr("oui", "on") : app.tr("non", "off"));
    }

    void rebuild(bool solve) {
        HierarchicalOptions options;
        options.epsilon = epsilon_;
        options.clustering = clustering_;
        solver_ = std::make_unique<HierarchicalSolver>(scene_, options);
        if (solve) solver_->solve();
        upload();
        // Start on a floor element at the short block's shadow edge (x 300 mm, z 150 mm)
        selected_ = -1;
        double best = 1e300;
        for (int i : leaves_) {
            const HierarchicalNode& n = solver_->nodes()[size_t(i)];
            const double d = glm::length(n.poly.centroid - point3(300, 0, 150));
            if (n.surface == 0 && d < best) best = d, selected_ = i;
        }
    }

    void upload() {
        const Mesh mesh = solver_->leafMesh();
        leaves_ = solver_->leafNodes();
        outlines_.clear();
        for (size_t e = 0; e < mesh.elements.size(); ++e)
            outlines_.push_back(mesh.elementPolygon(int(e)));
        renderer_ = std::make_unique<SceneRenderer>(mesh);
        showRadiosity(*renderer_, mesh, solver_->leafRadiosity());
        style_.tonemap.exposure = equilibriumExposure(mesh);
    }

    Scene scene_ = cornellBox();
    std::unique_ptr<HierarchicalSolver> solver_;
    std::unique_ptr<SceneRenderer> renderer_;
    std::vector<int> leaves_;       // the node of each displayed element
    std::vector<Polygon> outlines_; // the elements' outlines, for picking
    SceneStyle style_;
    double epsilon_ = 2e-4;
    bool clustering_ = false;
    int selected_ = -1;
};

} // namespace

RAD_DEMO_MAIN(HierarchicalDemo)
