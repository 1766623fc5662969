// Hierarchical radiosity (course step 12; Hanrahan, Salzman and Aupperle 1991): instead of
// meshing the scene and coupling every element with every other (n² form factors), each input
// polygon becomes the root of a tree (a quadtree for quads, a binary tree for triangles), and
// light is exchanged along *links* between nodes of any two trees, each at the coarsest level
// where it is accurate enough. A link (receiver <- source) carries the form factor F from the
// receiver to the source, a point-to-polygon estimate (Lambert's exact formula at a few points of
// the receiver) times a visibility fraction from a few rays through the RayCaster.
//
// The oracle (BF refinement): a link whose transported power rho·B_source·F·A_receiver exceeds
// epsilon (a fraction of the emitted power) is replaced by links from the children of the larger
// node, down to a smallest area. The power is counted with what the link may get wrong: the
// spread of F over the receiver's points, the spread of B over the source's leaves, and double
// when one end crosses the other's plane (part of it sees nothing). A solve alternates a few sweeps
// (gather over every link, then push-pull through each tree: what a node gathered is pushed down to
// its leaves, the leaves' radiosities are pulled up as area means) with re-refinement of the links
// as B changes. The leaves are the elements: leafMesh() returns them as a Mesh (T-vertices in
// Mesh::hanging), so the suite's display, images and exports work on the result.
//
// Hidden parts: each node knows the fraction of its area open to the room (HierarchicalNode::
// exposed; a floor under a block is not). A node gathers per open m² (its rays from the hidden
// part were blocked), its B is the mean over its open part, and a leaf wholly hidden is dark
// and linked to nothing. A receiver across the source's plane also widens its link's spread
// with points near its corners, so that a link whose 4 points all lie behind the source is
// split rather than dropped.
//
// Contact cuts (options.contactCuts): a polygon that another stands on is meshed into cells and
// cut along the contact lines before its trees are made (core/mesh/contact_cuts.h), so that no
// leaf mixes the buried floor under a block with the contact shadow beside it.
//
// Clustering (Smits, Arvo and Greenberg 1994): with options.clustering the trees of the polygons
// hang under a hierarchy of clusters (a bounding-volume hierarchy of their bounds). The first
// link is one, from the root cluster to itself; a link with a cluster at an end is estimated as
// an oriented exchange, A_source cos_r cos_s / (pi d²) with a cluster's cosine the mean of its
// polygons' cosines toward the other end (its projected area over its area, from the areas its
// polygons turn to each side of the three axes), times the visibility of a few rays between
// points of its polygons (each ray weighted by those polygons' own cosines), and is refined (the
// cluster opened) while the two are too close (their bounding spheres overlap) or its power
// exceeds epsilon. What a cluster gathers is pushed to every polygon under it alike (per m²),
// each reflecting it with its own rho.
#pragma once

#include "core/geometry/math.h"
#include "core/geometry/polygon.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"
#include "core/solvers/energy_balance.h"
#include "core/solvers/solver_progress.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace rad {

class RayCaster;
struct ScenePolygons;

// What decides that a link is too coarse.
//  - power (BF refinement, the default): its power rho·B·F·A, with the error terms of linkPower,
//    above epsilon x the emitted power. The leaves go where the light varies; the links grow
//    faster than the leaves as epsilon falls (each far pair of nodes shrinks on both ends).
//  - formFactor (Hanrahan et al.'s first oracle): either form factor, F_rs or F_sr = F_rs A_r /
//    A_s, above epsilon (a form factor). It ignores the light; with epsilon fixed the leaves are
//    set by minArea (every pair that touches is split down to it) and the links grow linearly
//    with them.
enum class HierarchicalOracle { power, formFactor };

struct HierarchicalOptions {
    HierarchicalOracle oracle = HierarchicalOracle::power;
    // power: refine a link whose power rho·B·F·A exceeds this x the emitted power;
    // formFactor: a link whose form factor (either way) exceeds this
    double epsilon = 2e-4;
    double minArea = 2e-5;    // nodes are not split below this fraction of the scene's total area
    int visibilityRays = 4;   // rays per link for its visibility fraction (jittered)
    double tolerance = 1e-4;  // relative change of the leaves' radiosity to stop sweeping at
    int maxIterations = 200;  // most sweeps, over every refinement pass
    int refinePasses = 4;     // re-refinements of the links after the first solve
    bool clustering = false;  // a cluster hierarchy above the polygons (else links start n²)
    bool contactCuts = false; // roots cut along the lines where polygons touch (rootOutlines)
    double cutCell = 0.125;   // the cells of a polygon so cut, a fraction of the scene's diagonal
    std::uint64_t seed = 1;   // of the visibility rays' jitter
};

// A node of a polygon's tree, or (clustering) of the cluster hierarchy above them.
struct HierarchicalNode {
    Polygon poly;     // its outline (convex); for a cluster only centroid and area are set
    int surface = -1; // index into Scene::surfaces (-1: a cluster)
    int polygon = -1; // the scene polygon it lies on (index in scenePolygons order)
    int parent = -1;  // -1: a root
    std::array<int, 4> child{-1, -1, -1, -1}; // its children (nodes), childCount of them
    int childCount = 0;         // 0: a leaf (an element); 2 (triangle, cluster) or 4 (quad)
    int level = 0;              // depth in its polygon's tree (clusters: 0)
    Radiosity B{0, 0, 0};       // area mean of its leaves' radiosity
    double bLow = 0, bHigh = 0; // the smallest and largest of its leaves' (largest band of) B
    Rgb gathered{0, 0, 0};      // irradiance gathered over its own links in the last sweep (W/m²)
    Rgb irradiance{0, 0, 0};    // leaves: everything gathered at it and above it (W/m²)
    point3 centre{0, 0, 0};     // of its bounding sphere
    double radius = 0;
    // The fraction of its area that is open to the room: a floor under a block, a wall behind
    // a cupboard touching it, sends and receives nothing there (polygons: the mean over its
    // leaves of a ray test at 16 points; clusters: 1)
    double exposed = 1;
    // Clusters: the area of their polygons turned toward +x, -x, +y, -y, +z, -z (a polygon counts
    // |n_i| of its area on the side of the sign of n_i), for the projected area toward any
    // direction (projectedArea)
    std::array<double, 6> facing{0, 0, 0, 0, 0, 0};
    bool cluster() const { return surface < 0; }
};

// A link: the receiver gathers F x B(source).
struct HierarchicalLink {
    int receiver = -1;
    int source = -1;
    float F = 0;            // receiver -> source, unoccluded
    float visibility = 1;   // fraction of the rays that got through (the link carries F x this)
    float spread = 0;       // largest minus smallest F over the receiver's points (its error)
    bool straddles = false; // either end crosses the other's plane (part of it is behind)
};

struct HierarchicalStats {
    size_t links = 0, leaves = 0, nodes = 0, clusterLinks = 0;
    size_t initialLinks = 0; // links after the first refinement
    int iterations = 0, refinements = 0;
    // Not the system's residual: the change between the last two sweeps, the leaves' open area
    // times their largest band of |B_new - B_old| over the same sum of |B_new| (1 before the
    // first sweep). converged() compares it with the tolerance; the CLI's JSON and demo 12 print
    // it under this name.
    double residual = 1;
    double refineSeconds = 0, solveSeconds = 0; // links (form factors, rays) and sweeps
    std::vector<double> history;                // `residual` after each sweep
};

class HierarchicalSolver {
  public:
    HierarchicalSolver(const Scene& scene, const HierarchicalOptions& options);
    ~HierarchicalSolver();
    HierarchicalSolver(const HierarchicalSolver&) = delete;
    HierarchicalSolver& operator=(const HierarchicalSolver&) = delete;

    // The whole solve: the first refinement, sweeps to the tolerance, then up to
    // options.refinePasses re-refinements each followed by sweeps. Returns the sweeps done.
    int solve(const ProgressCallback& progress = {});
    // One sweep (gather over every link, push-pull); returns the relative change of the leaves.
    double iterate();
    // Re-refines every link against the current radiosities; returns how many links it split.
    // The first call (made by the constructor) builds the links from the roots.
    size_t refine();

    const std::vector<HierarchicalNode>& nodes() const { return nodes_; }
    const std::vector<HierarchicalLink>& links() const { return links_; }
    const HierarchicalStats& stats() const { return stats_; }
    const HierarchicalOptions& options() const { return options_; }
    bool converged() const { return stats_.residual <= options_.tolerance; }
    EnergyBalance energy() const;

    // The leaves as elements (node index of each element in leafNodes), T-vertices listed.
    Mesh leafMesh() const;
    std::vector<int> leafNodes() const;
    std::vector<Radiosity> leafRadiosity() const; // in leafMesh() order

  private:
    struct Candidate {
        int receiver, source;
    };
    struct RootOutline {
        std::vector<point3> vertices;
        bool cutPiece = false; // a piece the contact cuts made (it has a corner on a contact line)
    };
    std::vector<std::vector<RootOutline>> rootOutlines(const ScenePolygons& flat) const;
    void findPlanes(const ScenePolygons& flat);
    void makeRoots(const ScenePolygons& flat);
    void buildClusters();
    bool split(int node); // makes the children (once); false when it cannot be split
    int decide(int receiver, int source, const HierarchicalLink& link) const; // node to split
    void refineCandidates(std::vector<Candidate> candidates);
    void estimate(const Candidate& c, HierarchicalLink& out) const;
    float visibility(const Candidate& c) const;
    double linkPower(int receiver, int source, const HierarchicalLink& link) const;
    Radiosity pushPull(int node, const Rgb& down, double& change, double& total);
    void pullClusters();
    point3 randomPoint(int node, std::uint64_t& state, vec3& normal) const;
    double exposedFraction(const Polygon& poly, int polygon) const;
    void settleExposure(); // the fractions of new nodes, and their ancestors' area means
    Rgb rhoOf(int node) const;
    Rgb emissionOf(int node) const;

    const Scene& scene_;
    HierarchicalOptions options_;
    std::unique_ptr<RayCaster> caster_;
    std::vector<HierarchicalNode> nodes_;
    std::vector<int> roots_; // the trees' roots (one per scene polygon, or its triangles)
    int rootCluster_ = -1;   // clustering: the top of the hierarchy
    std::vector<HierarchicalLink> links_;
    std::vector<std::vector<int>> linksOf_; // per node, its links as receiver (indices in links_)
    double areaScale_ = 1;                  // m² per scene unit²
    double threshold_ = 0;                  // epsilon x emitted power, watts
    double minArea_ = 0;                    // scene units²
    double maxRho_ = 0;             // the largest reflectance of any band (a cluster's bound)
    std::vector<int> planeOf_;      // per scene polygon, its flat piece (vertex sharing)
    std::vector<int> localPolygon_; // per scene polygon, its index in its surface
    std::vector<vec3> normalOf_;    // per scene polygon, its normal (a hit on its back: inside)
    double rayLength_ = 1;          // longer than the scene's diagonal
    std::vector<int> splitNodes_;   // split since the last settleExposure()
    bool refinedOnce_ = false;
    HierarchicalStats stats_;
};

} // namespace rad
