#include "gl/hemicube_view.h"

#include <array>

namespace rad {

void drawHemicubeCells(Painter& paint, const Hemicube& cube, const TangentFrame& frame,
                       const HemicubeView& view,
                       const std::function<Rgba(HemicubeFace, int, int)>& colour) {
    const int R = cube.resolution;
    const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const HemicubeFaceFrame& face = cube.faces[size_t(f)];
        for (int i = 0; i < face.width; ++i)
            for (int j = 0; j < face.height; ++j) {
                std::array<point3, 4> q;
                for (int k = 0; k < 4; ++k) {
                    vec3 local;
                    if (view.unfolded) { // cross cell (x0 + i, y0 + j) of the 2R x 2R image; image
                                         // up is -v
                        double x = (face.x0 + i + di[k]) * 1.0 / R - 1,
                               y = (face.y0 + j + dj[k]) * 1.0 / R - 1;
                        local = {x, -y, 0};
                    } else {
                        local = cube.cellDirection(HemicubeFace(f), i + di[k], j + dj[k]);
                    }
                    q[size_t(k)] = frame.toWorld(local * view.size);
                }
                paint.quad(q[0], q[1], q[2], q[3], colour(HemicubeFace(f), i, j));
                if (view.gridLines && R <= 16)
                    for (int k = 0; k < 4; ++k)
                        paint.line(q[size_t(k)], q[size_t((k + 1) % 4)], Rgba(0, 0, 0, 0.6f), 1);
            }
    }
}

Rgba itemColour(uint32_t id) {
    if (id == 0) return {0.12f, 0.13f, 0.16f};
    uint32_t h = id * 2654435761u; // Knuth's multiplicative hash: neighbours get far-apart colours
    return {0.35f + 0.6f * float((h >> 8) & 255) / 255.f,
            0.35f + 0.6f * float((h >> 16) & 255) / 255.f,
            0.35f + 0.6f * float((h >> 24) & 255) / 255.f};
}

} // namespace rad
