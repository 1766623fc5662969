// The overlay layout rule: every overlay (the text panel, the hint line, a message, a demo's plot,
// legend or inset) is placed where it does not cover the step's subject, the screen region of
// what the step is about. Overlays go to the corners and edges with room, stacked beside one
// another, shrunk when that saves the subject from shrinking; then the view is framed (the
// camera's image shifted and scaled, never enlarged) so the subject lies in the largest free
// rectangle. Pure geometry in pixels (origin top left, y down), no GL: the shell feeds it each
// frame and records what it laid out (Shell::laidOut) for the layout test.
#pragma once

#include <string>
#include <vector>

namespace rad {

// A rectangle of the screen in pixels, origin top left, y down.
struct ScreenRect {
    double x = 0, y = 0, w = 0, h = 0;
    double right() const { return x + w; }
    double bottom() const { return y + h; }
    bool empty() const { return !(w > 0 && h > 0); }
    // True when the interiors overlap (rectangles that only touch do not intersect).
    bool intersects(const ScreenRect& o) const {
        return !empty() && !o.empty() && x < o.right() && o.x < right() && y < o.bottom() &&
               o.y < bottom();
    }
    ScreenRect intersection(const ScreenRect& o) const;
};

enum class Corner { topLeft, topRight, bottomLeft, bottomRight };

// One overlay to place: its size in pixels at scale 1, the corners it may go to (the first is
// preferred), and the smallest scale it may be shrunk to (1: never shrunk).
struct PanelRequest {
    std::string name;
    double width = 0, height = 0;
    std::vector<Corner> corners{Corner::topRight, Corner::bottomRight, Corner::bottomLeft,
                                Corner::topLeft};
    double minScale = 0.6;
};

struct PlacedPanel {
    std::string name;
    ScreenRect rect;  // where it goes, already scaled
    double scale = 1; // 0: left out, no room on the screen even shrunk (rect empty)
    bool shown() const { return scale > 0; }
};

// The view's framing: a pixel p of the camera's image is drawn at centre + scale * (p - from).
struct ViewFraming {
    double scale = 1;
    double fromX = 0, fromY = 0, toX = 0, toY = 0;
    bool identity() const { return scale == 1 && fromX == toX && fromY == toY; }
    ScreenRect apply(const ScreenRect& r) const {
        return {toX + scale * (r.x - fromX), toY + scale * (r.y - fromY), scale * r.w, scale * r.h};
    }
};

struct Layout {
    std::vector<PlacedPanel> panels; // in the order requested
    ViewFraming framing;
    ScreenRect subject; // the subject's region once framed (empty: no subject declared)
    const PlacedPanel* find(const std::string& name) const;
};

// Places `requests` in order on a width x height screen, `margin` pixels from its edges and
// `gap` pixels from one another and from the subject, then frames the view. `subject` is the
// region of the subject in the camera's image, whole (it may reach past the screen; empty:
// none); the framing brings it inside the safe area, the screen less `safe` of its width and
// height on each side (projectors cut the edges).
Layout layOut(double width, double height, double margin, double gap, const ScreenRect& subject,
              const std::vector<PanelRequest>& requests, double safe = 0);

} // namespace rad
