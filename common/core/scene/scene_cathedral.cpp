// The cathedral (course, "Examples"): a Gothic basilica of `bays` bays, 6 m each, along +z.
//   nave     x in [-5.4, 5.4], under a pointed barrel vault (springing 20 m, apex 29.4 m)
//   arcades  piers 1.2 m square at x = +-6 every 6 m, pointed arches (springing 6.5 m), the wall
//            above them rising to the clerestory, whose windows (14-19 m) light the nave
//   aisles   x in [+-6.6, +-12], lean-to roofs (9 m at the wall, 12 m at the arcade), one window
//            (2.5-7.5 m) per bay in the outer walls
//   ends     west wall (z = 0) with a door and a great window, east wall with a tall window
// Windows are area lights filling openings cut in their walls (no two polygons overlap).
// Element counts for each size: core/scene/large_scenes.h (about 4 100 per bay at 0.5 m).
#include "core/scene/large_scenes.h"
#include "core/scene/scene_builder.h"

#include <cmath>

namespace rad {

namespace {

// A pointed (equilateral) arch over [z0, z1] springing at height y0: two circular arcs whose
// radius is the span, each centred on the opposite springing point; 2 * perSide + 1 points.
std::vector<std::pair<double, double>> pointedArch(double z0, double z1, double y0, int perSide) {
    const double span = z1 - z0;
    std::vector<std::pair<double, double>> pts;
    for (int i = 0; i <= perSide; ++i) { // from z0 up to the apex, arc centred on z1
        double t = (pi / 3) * i / perSide;
        pts.push_back({z1 - span * std::cos(t), y0 + span * std::sin(t)});
    }
    for (int i = perSide - 1; i >= 0; --i) { // down to z1, arc centred on z0
        double t = (pi / 3) * i / perSide;
        pts.push_back({z0 + span * std::cos(t), y0 + span * std::sin(t)});
    }
    return pts;
}

} // namespace

Scene cathedral(int bays) {
    // Dimensions (metres)
    const double bay = 6, length = bays * bay;
    const double naveHalf = 5.4, arcadeOut = 6.6, aisleOut = 12, pierHalf = 0.6;
    const double springing = 6.5, aisleWallTop = 9, aisleRoofTop = 12, clerestorySill = 13;
    const double vaultSpringing = 20;
    const int archSegments = 3, vaultSegments = 4; // per side of each pointed arch

    Scene s;
    s.name = "cathedral:" + std::to_string(bays);
    s.metresPerUnit = 1;
    int stone = s.addMaterial({"limestone", {0.62, 0.58, 0.50}, {0, 0, 0}});
    int paving = s.addMaterial({"paving", {0.42, 0.40, 0.36}, {0, 0, 0}});
    int wood = s.addMaterial({"oak_door", {0.30, 0.20, 0.12}, {0, 0, 0}});
    // Daylight through glass, W/m² leaving the inner face: deep blue-red stained glass in the
    // aisles, paler grisaille in the clerestory, the two great windows warm (west) and blue (east).
    int aisleGlass = s.addMaterial({"stained_glass", {0.08, 0.08, 0.08}, {30, 26, 48}});
    int clearGlass = s.addMaterial({"grisaille_glass", {0.08, 0.08, 0.08}, {60, 58, 52}});
    int westGlass = s.addMaterial({"rose_glass", {0.08, 0.08, 0.08}, {70, 40, 32}});
    int eastGlass = s.addMaterial({"apse_glass", {0.08, 0.08, 0.08}, {36, 40, 80}});
    SceneParts parts;

    // Piers: z ranges of the pier at every bay line (half piers, responds, at the end walls)
    std::vector<std::pair<double, double>> piers;
    for (int k = 0; k <= bays; ++k)
        piers.push_back({std::max(0.0, k * bay - pierHalf), std::min(length, k * bay + pierHalf)});

    // Floor: a conforming grid on the pier and arcade lines, less the piers' footprints
    {
        PlaneGrid g{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
        std::vector<double> xs = {-aisleOut, -arcadeOut, -naveHalf, naveHalf, arcadeOut, aisleOut},
                            zs;
        std::vector<Opening> feet;
        for (auto [z0, z1] : piers) {
            zs.push_back(z0), zs.push_back(z1);
            feet.push_back({-arcadeOut, -naveHalf, z0, z1});
            feet.push_back({naveHalf, arcadeOut, z0, z1});
        }
        parts.add("floor", paving, wallCells(g, xs, zs, feet));
    }

    for (int side : {-1, 1}) {
        const double sx = side;
        // Piers: the sides that the room sees (no top: the arcade wall stands on it)
        for (auto [z0, z1] : piers) {
            BoxFaces f;
            f.top = false;
            f.zLo = z0 > 0, f.zHi = z1 < length;
            point3 lo{std::min(sx * naveHalf, sx * arcadeOut), 0, z0};
            point3 hi{std::max(sx * naveHalf, sx * arcadeOut), springing, z1};
            parts.add("column", stone, boxFaces(lo, hi, f));
        }
        // Arcade wall: its nave face up to the clerestory sill, its aisle face up to the aisle
        // roof, cut in vertical strips under each arch; the arch soffits between the faces
        for (double x : {naveHalf, arcadeOut}) {
            const vec3 front{x == naveHalf ? -sx : sx, 0, 0};
            const double top = x == naveHalf ? clerestorySill : aisleRoofTop;
            std::vector<Loop> strips;
            for (auto [z0, z1] : piers)
                strips.push_back(facing({{sx * x, springing, z0},
                                         {sx * x, springing, z1},
                                         {sx * x, top, z1},
                                         {sx * x, top, z0}},
                                        front));
            for (int k = 0; k < bays; ++k) {
                auto arch = pointedArch(piers[size_t(k)].second, piers[size_t(k) + 1].first,
                                        springing, archSegments);
                for (size_t i = 0; i + 1 < arch.size(); ++i) {
                    auto [za, ya] = arch[i];
                    auto [zb, yb] = arch[i + 1];
                    strips.push_back(facing(
                        {{sx * x, ya, za}, {sx * x, yb, zb}, {sx * x, top, zb}, {sx * x, top, za}},
                        front));
                }
            }
            parts.add("arcade", stone, strips);
        }
        for (int k = 0; k < bays; ++k) {
            const double z0 = piers[size_t(k)].second, z1 = piers[size_t(k) + 1].first;
            auto arch = pointedArch(z0, z1, springing, archSegments);
            std::vector<Loop> soffits;
            for (size_t i = 0; i + 1 < arch.size(); ++i) {
                auto [za, ya] = arch[i];
                auto [zb, yb] = arch[i + 1];
                // Faces the inside of the opening: towards the middle of the springing line
                vec3 towards =
                    vec3{0, springing, 0.5 * (z0 + z1)} - vec3{0, 0.5 * (ya + yb), 0.5 * (za + zb)};
                soffits.push_back(facing({{sx * naveHalf, ya, za},
                                          {sx * naveHalf, yb, zb},
                                          {sx * arcadeOut, yb, zb},
                                          {sx * arcadeOut, ya, za}},
                                         towards));
            }
            parts.add("arcade", stone, soffits);
        }

        // Clerestory: the nave wall above the arcade, one window per bay
        {
            PlaneGrid g{{sx * naveHalf, 0, 0}, {0, 0, 1}, {0, 1, 0}, {-sx, 0, 0}};
            std::vector<double> zs = {0}, ys = {clerestorySill, 14, 19, vaultSpringing};
            std::vector<Opening> windows;
            for (int k = 0; k < bays; ++k) {
                double c = (k + 0.5) * bay;
                zs.push_back(c - 1.5), zs.push_back(c + 1.5), zs.push_back((k + 1) * bay);
                windows.push_back({c - 1.5, c + 1.5, 14, 19});
            }
            parts.add("nave_wall", stone, wallCells(g, zs, ys, windows));
            for (auto& w : windows) parts.add("window", clearGlass, g.rect(w.u0, w.u1, w.v0, w.v1));
        }
        // Aisle outer wall, one window per bay
        {
            PlaneGrid g{{sx * aisleOut, 0, 0}, {0, 0, 1}, {0, 1, 0}, {-sx, 0, 0}};
            std::vector<double> zs = {0}, ys = {0, 2.5, 7.5, aisleWallTop};
            std::vector<Opening> windows;
            for (int k = 0; k < bays; ++k) {
                double c = (k + 0.5) * bay;
                zs.push_back(c - 1.2), zs.push_back(c + 1.2), zs.push_back((k + 1) * bay);
                windows.push_back({c - 1.2, c + 1.2, 2.5, 7.5});
            }
            parts.add("aisle_wall", stone, wallCells(g, zs, ys, windows));
            for (auto& w : windows) parts.add("window", aisleGlass, g.rect(w.u0, w.u1, w.v0, w.v1));
        }
        // Aisle roof: a lean-to, one plane from the outer wall up to the arcade wall
        parts.add("aisle_roof", stone,
                  facing({{sx * aisleOut, aisleWallTop, 0},
                          {sx * arcadeOut, aisleRoofTop, 0},
                          {sx * arcadeOut, aisleRoofTop, length},
                          {sx * aisleOut, aisleWallTop, length}},
                         {0, -1, 0}));
    }

    // Vault: a pointed barrel vault over the nave, planar strips along its length
    auto vault = pointedArch(-naveHalf, naveHalf, vaultSpringing, vaultSegments); // (x, y) pairs
    {
        std::vector<Loop> strips;
        for (size_t i = 0; i + 1 < vault.size(); ++i) {
            auto [xa, ya] = vault[i];
            auto [xb, yb] = vault[i + 1];
            vec3 towards = vec3{0, vaultSpringing, 0} - vec3{0.5 * (xa + xb), 0.5 * (ya + yb), 0};
            strips.push_back(
                facing({{xa, ya, 0}, {xb, yb, 0}, {xb, yb, length}, {xa, ya, length}}, towards));
        }
        parts.add("vault", stone, strips);
    }

    // End walls: the nave's cross-section (a grid around the openings, the gable under the vault
    // in vertical strips) and the aisles' (one trapezoid each)
    for (double z : {0.0, length}) {
        const bool west = z == 0;
        const vec3 front{0, 0, west ? 1.0 : -1.0};
        PlaneGrid g{{0, 0, z}, {1, 0, 0}, {0, 1, 0}, front};
        std::vector<double> xs, ys;
        std::vector<Opening> openings;
        Opening window, door{-1.5, 1.5, 0, 4.5};
        if (west) {
            window = {-2.5, 2.5, 10, 18};
            xs = {-naveHalf, -2.5, -1.5, 1.5, 2.5, naveHalf}, ys = {0, 4.5, 10, 18, vaultSpringing};
            openings = {window, door};
            parts.add("door", wood, g.rect(door.u0, door.u1, door.v0, door.v1));
        } else {
            window = {-2, 2, 5, 18};
            xs = {-naveHalf, -2, 2, naveHalf}, ys = {0, 5, 18, vaultSpringing};
            openings = {window};
        }
        // The great window, cut on the grid lines so that it meets the wall vertex to vertex
        std::vector<Loop> panes;
        for (size_t i = 0; i + 1 < xs.size(); ++i)
            for (size_t j = 0; j + 1 < ys.size(); ++j)
                if (window.contains(0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1])))
                    panes.push_back(g.rect(xs[i], xs[i + 1], ys[j], ys[j + 1]));
        parts.add(west ? "west_window" : "east_window", west ? westGlass : eastGlass, panes);
        std::vector<Loop> wall = wallCells(g, xs, ys, openings);
        for (size_t i = 0; i + 1 < vault.size(); ++i) {
            auto [xa, ya] = vault[i];
            auto [xb, yb] = vault[i + 1];
            wall.push_back(
                facing({{xa, vaultSpringing, z}, {xb, vaultSpringing, z}, {xb, yb, z}, {xa, ya, z}},
                       front));
        }
        for (int side : {-1, 1})
            wall.push_back(facing({{side * arcadeOut, 0, z},
                                   {side * aisleOut, 0, z},
                                   {side * aisleOut, aisleWallTop, z},
                                   {side * arcadeOut, aisleRoofTop, z}},
                                  front));
        parts.add("end_wall", stone, wall);
    }
    parts.addTo(s);

    // Camera: a visitor just inside the west door, looking down the nave to the east window
    Camera cam;
    cam.eye = {0, 1.7, std::min(2.0, 0.4 * length)};
    cam.target = {0, 9, length};
    cam.fovYDegrees = 60;
    s.camera = cam;
    return s;
}

} // namespace rad
