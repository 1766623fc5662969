// Building blocks for the built-in large scenes: oriented quads, walls cut into a grid around
// their openings, and boxes. Every loop comes out counter-clockwise seen from the side it is
// asked to face, so the scenes say where light goes rather than count vertex orders.
#pragma once

#include "core/scene/scene.h"

#include <string>
#include <vector>

namespace rad {

using Loop = std::vector<point3>;

// A rectangle's grid in a plane: the point at (u, v) is origin + u * uAxis + v * vAxis.
struct PlaneGrid {
    point3 origin{0, 0, 0};
    vec3 uAxis{1, 0, 0};
    vec3 vAxis{0, 1, 0};
    vec3 front{0, 0, 1}; // the side the loops face (normal to the plane)

    point3 at(double u, double v) const { return origin + u * uAxis + v * vAxis; }
    // The rectangle [u0,u1] x [v0,v1], facing `front`.
    Loop rect(double u0, double u1, double v0, double v1) const;
};

// An opening in a wall, in the grid's (u, v) coordinates.
struct Opening {
    double u0, u1, v0, v1;
    bool contains(double u, double v) const { return u > u0 && u < u1 && v > v0 && v < v1; }
};

// Reverses the loop when its normal points away from `front`; drops repeated vertices.
Loop facing(Loop loop, const vec3& front);

// The cells of the grid on the sorted breaks, less the cells inside an opening. Cells meet
// vertex to vertex, so the wall is conforming; the openings are filled by the caller.
std::vector<Loop> wallCells(const PlaneGrid& g, const std::vector<double>& uBreaks,
                            const std::vector<double>& vBreaks,
                            const std::vector<Opening>& openings);

// The faces of the box [lo, hi], facing outwards (a closed solid seen from the room), without
// the faces the caller leaves out (a face on the floor or against a wall is hidden).
struct BoxFaces {
    bool bottom = false, top = true;
    bool xLo = true, xHi = true, zLo = true, zHi = true;
};
std::vector<Loop> boxFaces(const point3& lo, const point3& hi, const BoxFaces& which = {});

// Surfaces gathered by name in the order first seen, then added to the scene at once.
struct SceneParts {
    struct Part {
        std::string name;
        int material;
        std::vector<Loop> loops;
    };
    std::vector<Part> parts;

    void add(const std::string& name, int material, const std::vector<Loop>& loops);
    void add(const std::string& name, int material, const Loop& loop) {
        add(name, material, std::vector<Loop>{loop});
    }
    void addTo(Scene& scene) const;
};

} // namespace rad
