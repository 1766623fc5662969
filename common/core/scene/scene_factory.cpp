// The factory (course, "Examples"): a shed-roofed hall of `spans` x `spans` machine bays.
//   hall     spans * 8 m wide (x), spans * 8 + 4 m deep (z), walls 5 m high
//   roof     one sawtooth per 8 m span: a slope from 8 m down to 5 m, and a vertical north
//            light (facing +x) whose glazed panes, 3.2 x 2.4 m every 4 m, are the skylights
//   machines one per bay, a box with (every other one) a smaller head on top, colour-coded
//   lamps    one above each machine at 4.2 m: a small box whose emitting bottom faces down
// Openings and footprints are cut out of the walls, floor and machine tops: no two polygons
// overlap. Element counts for each size: core/scene/large_scenes.h.
#include "core/scene/large_scenes.h"
#include "core/scene/scene_builder.h"

namespace rad {

Scene factory(int spans) {
    // Dimensions (metres)
    const double span = 8, pitch = 8, endAisle = 2;
    const double width = spans * span, depth = spans * pitch + 2 * endAisle;
    const double eaves = 5, ridge = 8, paneLow = 5.3, paneHigh = 7.7, module = 4, paneMargin = 0.4;
    const double lampHeight = 4.2, lampHalf = 0.3, lampHousing = 0.2;
    const double machineWidths[3] = {3.5, 2.5, 4.5};  // x, by span
    const double machineDepths[3] = {3.0, 4.0, 2.4};  // z, by row
    const double machineHeights[3] = {1.2, 1.8, 2.4}; // by bay
    const double headHeight = 0.9;

    Scene s;
    s.name = "factory:" + std::to_string(spans);
    s.metresPerUnit = 1;
    int concrete = s.addMaterial({"concrete", {0.45, 0.44, 0.42}, {0, 0, 0}});
    int brick = s.addMaterial({"painted_brick", {0.60, 0.58, 0.55}, {0, 0, 0}});
    int roofing = s.addMaterial({"roof_white", {0.70, 0.70, 0.70}, {0, 0, 0}});
    int green = s.addMaterial({"machine_green", {0.20, 0.38, 0.30}, {0, 0, 0}});
    int orange = s.addMaterial({"machine_orange", {0.65, 0.33, 0.08}, {0, 0, 0}});
    int housing = s.addMaterial({"lamp_housing", {0.30, 0.30, 0.30}, {0, 0, 0}});
    // North-light daylight through the glazing, and sodium-white lamps, W/m² leaving the face.
    int daylight = s.addMaterial({"sky_glass", {0.08, 0.08, 0.08}, {100, 110, 125}});
    int lampLight = s.addMaterial({"lamp_light", {0.10, 0.10, 0.10}, {600, 540, 450}});
    SceneParts parts;

    auto rowCentre = [&](int r) { return endAisle + (r + 0.5) * pitch; };
    auto machineHalf = [&](int sp, int r) {
        return vec3{0.5 * machineWidths[sp % 3], machineHeights[(sp + 2 * r) % 3],
                    0.5 * machineDepths[r % 3]};
    };

    // Floor: per span, a grid on the machines' footprints (rows share their z breaks, so spans
    // meet vertex to vertex)
    for (int sp = 0; sp < spans; ++sp) {
        const double x0 = sp * span, xc = x0 + 0.5 * span, w = machineHalf(sp, 0).x;
        PlaneGrid g{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
        std::vector<double> xs = {x0, xc - w, xc + w, x0 + span}, zs = {0};
        std::vector<Opening> feet;
        for (int r = 0; r < spans; ++r) {
            double zc = rowCentre(r), d = machineHalf(sp, r).z;
            zs.push_back(zc - d), zs.push_back(zc + d);
            feet.push_back({xc - w, xc + w, zc - d, zc + d});
        }
        zs.push_back(depth);
        parts.add("floor", concrete, wallCells(g, xs, zs, feet));
    }

    // Machines and lamps, one per bay
    for (int sp = 0; sp < spans; ++sp)
        for (int r = 0; r < spans; ++r) {
            const point3 c{(sp + 0.5) * span, 0, rowCentre(r)};
            const vec3 h = machineHalf(sp, r);
            const int paint = (sp + r) % 2 ? orange : green;
            const bool head = (sp + r) % 2 == 0;
            BoxFaces sides;
            sides.top = !head;
            parts.add("machine", paint,
                      boxFaces({c.x - h.x, 0, c.z - h.z}, {c.x + h.x, h.y, c.z + h.z}, sides));
            if (head) {
                // The base's top less the head's footprint, then the head
                PlaneGrid g{{0, h.y, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
                Opening foot{c.x - 0.5 * h.x, c.x + 0.5 * h.x, c.z - 0.5 * h.z, c.z + 0.5 * h.z};
                parts.add("machine", paint,
                          wallCells(g, {c.x - h.x, foot.u0, foot.u1, c.x + h.x},
                                    {c.z - h.z, foot.v0, foot.v1, c.z + h.z}, {foot}));
                parts.add("machine", paint,
                          boxFaces({foot.u0, h.y, foot.v0}, {foot.u1, h.y + headHeight, foot.v1}));
            }
            BoxFaces shade;
            shade.bottom = false;
            parts.add("lamp_housing", housing,
                      boxFaces({c.x - lampHalf, lampHeight, c.z - lampHalf},
                               {c.x + lampHalf, lampHeight + lampHousing, c.z + lampHalf}, shade));
            PlaneGrid g{{0, lampHeight, 0}, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
            parts.add("lamp", lampLight,
                      g.rect(c.x - lampHalf, c.x + lampHalf, c.z - lampHalf, c.z + lampHalf));
        }

    // Roof: per span a slope facing down into the hall, and the north light's vertical face
    // (facing +x, into the span it lights): a frame around its panes, the panes the skylights
    for (int sp = 0; sp < spans; ++sp) {
        const double x0 = sp * span, x1 = x0 + span;
        parts.add("roof", roofing,
                  facing({{x0, ridge, 0}, {x1, eaves, 0}, {x1, eaves, depth}, {x0, ridge, depth}},
                         {0, -1, 0}));
        PlaneGrid g{{x0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
        std::vector<double> zs = {0}, ys = {eaves, paneLow, paneHigh, ridge};
        std::vector<Opening> panes;
        for (double z = 0; z + module <= depth + 1e-9; z += module) {
            zs.push_back(z + paneMargin), zs.push_back(z + module - paneMargin),
                zs.push_back(z + module);
            panes.push_back({z + paneMargin, z + module - paneMargin, paneLow, paneHigh});
        }
        parts.add("roof", roofing, wallCells(g, zs, ys, panes));
        for (auto& p : panes) parts.add("skylight", daylight, g.rect(p.u0, p.u1, p.v0, p.v1));
    }

    // Walls: west and east along the hall, and the sawtooth gables at both ends
    std::vector<Loop> walls;
    walls.push_back(
        facing({{0, 0, 0}, {0, 0, depth}, {0, eaves, depth}, {0, eaves, 0}}, {1, 0, 0}));
    walls.push_back(facing(
        {{width, 0, 0}, {width, 0, depth}, {width, eaves, depth}, {width, eaves, 0}}, {-1, 0, 0}));
    for (double z : {0.0, depth})
        for (int sp = 0; sp < spans; ++sp) {
            const double x0 = sp * span, x1 = x0 + span;
            walls.push_back(facing({{x0, 0, z}, {x1, 0, z}, {x1, eaves, z}, {x0, ridge, z}},
                                   {0, 0, z == 0 ? 1.0 : -1.0}));
        }
    parts.add("wall", brick, walls);
    parts.addTo(s);

    // Camera: from the south-east corner across the hall, towards the lit north lights
    Camera cam;
    cam.eye = {width - 1, 1.8, depth - 1};
    cam.target = {0.35 * width, 3.0, 0.35 * depth};
    cam.fovYDegrees = 60;
    s.camera = cam;
    return s;
}

} // namespace rad
