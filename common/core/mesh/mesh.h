// Meshing (course step 1, "discretise the scene into n surfaces"): every surface polygon is cut
// into patches, which shoot light, and each patch into elements, which receive it and are
// displayed (two roles, two types). Elements remember their patch; vertices are shared by the
// elements of one flat piece of one surface, never across surfaces or creases, so Gouraud
// averaging stays on one surface.
#pragma once

#include "core/geometry/polygon.h"
#include "core/scene/scene.h"

#include <array>
#include <string>
#include <vector>

namespace rad {

struct Element {
    int patch = -1;   // the patch this element belongs to
    int surface = -1; // index into Scene::surfaces
    int plane = -1;   // flat piece of the surface (vertices are shared within it)
    std::array<int, 4> corners{-1, -1, -1, -1}; // indices into Mesh::vertices, counter-clockwise
    int cornerCount = 0;                        // 3 or 4
    vec3 normal{0, 0, 0};
    double area = 0;
    point3 centre{0, 0, 0};
    int level = 0;    // subdivision depth (0 = from the uniform mesh)
    int polygon = -1; // the polygon of its surface it was cut from
};

struct Patch {
    int surface = -1;
    std::vector<int> elements; // its elements, in Mesh::elements
    Polygon polygon;           // its outline (convex), with normal, area, centroid
};

// A vertex in the middle of another element's edge (left by adaptive subdivision): for display
// its value is interpolated along that edge, so Gouraud shading shows no crack at the T.
struct HangingVertex {
    int vertex = -1; // the hanging vertex
    int host = -1;   // the element whose edge it lies on (not one of its corners)
    int from = -1;   // that edge's end vertices
    int to = -1;
    double t = 0.5; // position along the edge: (1 - t) * from + t * to
};

struct MeshOptions {
    double patchSize = 0;   // largest patch edge, scene units; 0: one patch per polygon
    double elementSize = 0; // largest element edge; 0: one element per patch
    double maxElements = double(1 << 24); // most elements meshed (about 8 GiB of mesh and solver)
    std::string sizeHint = "use larger elements"; // how the user asks for fewer (an option)
};

// Bytes one element costs, mesh and solver state together (an estimate, for the messages).
constexpr double bytesPerElement = 512;

struct Mesh {
    std::vector<point3> vertices;
    std::vector<Element> elements;
    std::vector<Patch> patches;
    std::vector<Rgb> surfaceRho;        // per surface, from its material
    std::vector<Rgb> surfaceEmission;   // per surface, W/m²
    double metresPerUnit = 1;           // from the scene: areas in watts need (metres/unit)²
    std::vector<HangingVertex> hanging; // T-vertices (empty for a uniform mesh)

    const Rgb& rho(const Element& e) const { return surfaceRho[size_t(e.surface)]; }
    const Rgb& emission(const Element& e) const { return surfaceEmission[size_t(e.surface)]; }
    Polygon elementPolygon(int e) const; // an element's outline as a Polygon
    double totalArea() const;
    double squareMetresPerUnit() const { return metresPerUnit * metresPerUnit; }
};

// The outlines of a mesh's elements, in element order (the receivers of a row, the polygons a
// ray caster over the elements holds).
std::vector<Polygon> elementPolygons(const Mesh& mesh);

// Cuts every polygon of the scene into a grid (quads) or a triangular grid (triangles) whose
// edges are at most the sizes asked. Edges shared by two polygons of one flat piece of a surface
// are cut the same way, so the elements meet vertex to vertex (no T-junctions).
// Throws InputError, before anything is allocated, when the mesh would have more than
// options.maxElements elements (counts kept in double: any size, even 1e-320, gives a number).
Mesh meshScene(const Scene& scene, const MeshOptions& options);

// The elements of the uniform mesh, counted before meshing (the cuts of each polygon, not yet
// tied to its neighbours'), in double: never overflows.
double estimateElements(const Scene& scene, const MeshOptions& options);

// Throws InputError naming the count, the limit, its memory and options.sizeHint when `elements`
// is above options.maxElements; `what` says whose count it is ("the mesh", "adaptive ...").
void checkElementCount(double elements, const MeshOptions& options, const std::string& what);

} // namespace rad
