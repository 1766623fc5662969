#include "shell/common/shell.h"

#include "core/base/error.h"
#include "core/display/camera_matrices.h"
#include "core/io/utf8.h"
#include "gl/gl.h"
#include "shell/common/key_string.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <stdexcept>

namespace rad {

namespace {

// The subject's safe margin, a fraction of the screen's width and height on each side
constexpr double safeMargin = 0.03;

const Rgba titleColour{1, 1, 1}, formulaColour{1.0f, 0.88f, 0.55f}, valueColour{0.85f, 0.95f, 1.0f},
    noteColour{0.72f, 0.74f, 0.78f}, panelColour{0.0f, 0.0f, 0.0f, 0.62f},
    // over a picture that fills the view (seen from inside: step 11's bright windows showed
    // through, and the grey notes were lost on them), the panels are darker
    panelOverPicture{0.0f, 0.0f, 0.0f, 0.82f};
const Rgb background{0.085, 0.095, 0.115};

std::string superscript(int n) {
    static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string s = n < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
    return s;
}

} // namespace

double App::uiScale() const {
    return std::min(height_ / 1080.0, width_ / 1920.0) * textScale_;
}

std::string App::number(double v, int digits) const {
    char buf[64];
    if (!std::isfinite(v)) return v != v ? "NaN" : v > 0 ? "∞" : "−∞";
    double a = std::abs(v);
    std::string s;
    if (a == 0 || (a >= 1e-3 && a < 1e5)) {
        int decimals =
            a == 0 ? digits - 1 : std::max(0, digits - 1 - int(std::floor(std::log10(a))));
        // a value that rounds up to the next power of ten keeps its count of digits: 0.99999999
        // at 7 digits reads 1.000000, as 1.00000001 does (not 1.0000000)
        if (decimals > 0 && std::round(a * std::pow(10.0, decimals)) >= std::pow(10.0, digits))
            --decimals;
        std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
        s = buf;
    } else {
        int e = int(std::floor(std::log10(a)));
        double m = v / std::pow(10.0, e);
        if (std::abs(std::round(m * std::pow(10.0, digits - 1))) >= std::pow(10.0, digits))
            m /= 10, ++e;
        std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1), m);
        s = std::string(buf) + "·10" + superscript(e);
    }
    if (s[0] == '-') s = "−" + s.substr(1); // the minus sign, not a hyphen
    if (language_ == Language::fr) std::replace(s.begin(), s.end(), '.', ',');
    return s;
}

std::string App::count(long long n) const {
    const std::string digits = std::to_string(n < 0 ? -n : n);
    const std::string separator = language_ == Language::fr ? "\u202f" : ",";
    std::string out;
    for (size_t k = 0; k < digits.size(); ++k) {
        if (k > 0 && (digits.size() - k) % 3 == 0) out += separator;
        out += digits[k];
    }
    return n < 0 ? "−" + out : out;
}

std::string App::surfaceName(const std::string& name) const {
    static const std::pair<const char*, const char*> french[] = {
        {"floor", "sol"},
        {"ceiling", "plafond"},
        {"light", "lampe"},
        {"back_wall", "mur du fond"},
        {"left_wall", "mur gauche"},
        {"right_wall", "mur droit"},
        {"short_block", "bloc bas"},
        {"tall_block", "bloc haut"},
        {"grey_emitter", "émetteur gris"},
        {"cathedral", "cathédrale"},
        {"factory", "usine"},
    };
    // A built-in large scene's size stays after its name: "cathedral:6"
    const size_t colon = name.find(':');
    const std::string base = name.substr(0, colon),
                      rest = colon == std::string::npos ? "" : name.substr(colon);
    for (const auto& [en, fr] : french)
        if (base == en) {
            if (language_ == Language::fr) return fr + rest;
            std::string shown = base + rest; // English: the name with spaces for underscores
            std::replace(shown.begin(), shown.end(), '_', ' ');
            return shown;
        }
    return name;
}

double App::minTextSize() const {
    // Read from the back row: a capital at least 2.2 % of the screen's height (17 px at 768
    // pixels high, 24 px at 1080), times the viewer's text scale. The size asked of the text
    // layer is the font's pixel height (ascent - descent); a DejaVu Sans capital is 1493 of its
    // 2384 units (0.626), and the floor aims at 2.25 % so that the rasterised capital, measured
    // in pixels (TextOnScreen.CapitalsAreReadableFromTheBackRow), clears 2.2 %.
    constexpr double capitalShare = 0.0225, capitalOfSize = 1493.0 / 2384.0;
    return textScale_ * capitalShare * height_ / capitalOfSize;
}

PlacedPanel App::panel(const std::string& name) const {
    if (const PlacedPanel* p = layout_.find(name))
        return {p->name, p->rect, p->scale * panelScale_};
    return {name, {}, 0};
}

glm::dmat4 App::clipFromWorld(const Bounds& scene) const {
    const glm::dmat4 raw =
        rad::clipFromWorld(camera_, double(width_) / height_, depthRangeFor(camera_, scene));
    const ViewFraming& f = layout_.framing;
    if (f.identity()) return raw;
    // A pixel p of the camera's image goes to to + scale (p - from): in clip coordinates,
    // x' = scale x + tx w and y' = scale y + ty w (pixels: x right, y down)
    glm::dmat4 frame(1.0);
    frame[0][0] = frame[1][1] = f.scale;
    frame[3][0] = f.scale - 1 + 2 * (f.toX - f.scale * f.fromX) / width_;
    frame[3][1] = 1 - f.scale - 2 * (f.toY - f.scale * f.fromY) / height_;
    return frame * raw;
}

App::PixelRay App::rayThrough(int x, int y, const Bounds& scene) const {
    const glm::dmat4 worldFromClip = glm::inverse(clipFromWorld(scene));
    const double nx = (x + 0.5) / width_ * 2 - 1, ny = 1 - (y + 0.5) / height_ * 2;
    const glm::dvec4 a = worldFromClip * glm::dvec4(nx, ny, -1, 1),
                     b = worldFromClip * glm::dvec4(nx, ny, 1, 1);
    return {point3(a) / a.w, point3(b) / b.w};
}

void App::label(const point3& at, const std::string& utf8, const Rgba& colour, double size,
                double rise) {
    const std::string t = sanitizeUtf8(utf8);
    vec2 px;
    if (!painter_->toPixels(at, px)) return;
    // Read from the back row: never under the smallest text (capitals 2.2 % of the height)
    const double s = std::max(size * uiScale(), minTextSize());
    const double baseline = rise > 0 ? px.y - rise * uiScale() : px.y + text_->ascent(s) / 2;
    const double w = text_->width(t, s), x = px.x - w / 2;
    // On a dark plate (drawn by the shell under the labels, after Demo::draw): the label reads
    // over a light or a coloured wall too
    const double pad = std::round(0.18 * s), top = baseline - text_->ascent(s);
    plates_.push_back({x - pad, top - pad / 2, w + 2 * pad, text_->lineHeight(s) + pad,
                       Rgba(0, 0, 0, 0.78f * colour.a)});
    text_->add(t, x, baseline, s, colour);
}

Shell::Shell(std::unique_ptr<Demo> demo, std::string program, Language language, bool offscreen)
    : demo_(std::move(demo)), program_(std::move(program)) {
    language_ = language;
    offscreen_ = offscreen;
    step_ = findCourseStep(demo_->courseStep());
    declareDemoKeys();
}

Shell::~Shell() = default;

void App::work(const std::string& line, std::function<void()> work) {
    if (offscreen_) {
        work();
        return;
    }
    if (!pending_) progressBeforeWork_ = progress_;
    pending_ = std::move(work);
    pendingShown_ = false;
    progress_ = sanitizeUtf8(line);
}

void App::message(const std::string& text) {
    message_ = sanitizeUtf8(text);
    std::printf("%s\n", message_.c_str());
    std::fflush(stdout);
    messageUntil_ = now() + 4;
}

double App::now() const {
    static const auto start = std::chrono::steady_clock::now();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Shell::prepare(int width, int height) {
    resize(width, height);
    if (!painter_) painter_ = std::make_unique<Painter>();
    if (!text_) text_ = std::make_unique<TextRenderer>();
}

void Shell::start(int width, int height) {
    prepare(width, height);
    demo_->setup(*this);
    demo_->reset(*this);
}

void Shell::renderWaiting() {
    glViewport(0, 0, width_, height_);
    glClearColor(float(background.r), float(background.g), float(background.b), 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    text_->setMinimumSize(minTextSize());
    const double s = uiScale(), margin = 24 * s, pad = 16 * s;
    std::string title = step_ ? tr("Étape ", "Step ") + std::to_string(step_->number) + " — " +
                                    tr(step_->titleFr, step_->titleEn)
                              : program_;
    const std::string line = tr("calcul en cours…", "computing…");
    const double ts = 40 * s, ls = 30 * s;
    const double w = std::max(text_->width(title, ts, Weight::bold), text_->width(line, ls));
    const double h = text_->lineHeight(ts) + text_->lineHeight(ls);
    painter_->begin2D(width_, height_);
    painter_->rect(margin, margin, w + 2 * pad, h + 2 * pad, panelColour);
    painter_->flush({false, false});
    text_->add(title, margin + pad, margin + pad + text_->ascent(ts), ts, titleColour,
               Weight::bold);
    text_->add(line, margin + pad, margin + pad + text_->lineHeight(ts) + text_->ascent(ls), ls,
               valueColour);
    text_->flush(width_, height_);
}

void Shell::resize(int width, int height) {
    width_ = std::max(width, 1);
    height_ = std::max(height, 1);
}

void Shell::render(bool capture) {
    // Work asked for by App::work whose announcing frame is on screen: now
    if (pending_ && pendingShown_) {
        const std::function<void()> work = std::move(pending_);
        pending_ = nullptr;
        progress_ = progressBeforeWork_;
        work();
    }
    if (pending_) pendingShown_ = true; // this frame announces it
    const bool working = animate_ || !progress_.empty();
    if (working) lastWork_ = now();
    // The floor of every text drawn, the demos' panels' included: capitals 2.2 % of the height.
    // The text scale of `*` enlarges the shell's text (panel, hint, help) and the 3D labels.
    text_->setMinimumSize(minTextSize() / textScale_);
    text_->resetSmallestDrawn();
    layOutFrame(capture);
    glViewport(0, 0, width_, height_);
    glClearColor(float(background.r), float(background.g), float(background.b), 1);
    glClearDepthf(1.f);
    glClearStencil(0);
    glDepthMask(GL_TRUE);
    glStencilMask(0xff);
    // Stencil too, though no demo uses it: llvmpipe keeps depth and stencil in one 32-bit word,
    // and clearing both is a plain fill where depth alone is a masked rewrite of every word
    // (measured: 2.4 ms -> 1.0 ms a frame at 1280x720, bench_large_scene_display).
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    painter_->begin3D(clipFromWorld(Bounds{{-1, -1, -1}, {1, 1, 1}}), width_, height_);
    plates_.clear();
    painter_->resetDrawn();
    demo_->draw(*this);
    drawn_ = painter_->drawn();
    painter_->flush();
    if (!plates_.empty()) { // the labels' plates, under their text
        painter_->begin2D(width_, height_);
        for (const Plate& p : plates_) painter_->rect(p.x, p.y, p.w, p.h, p.colour);
        painter_->flush({false, false});
    }
    text_->flush(width_, height_);
    drawOverlay(capture);
    smallestText_ = text_->smallestDrawn();
    // Work that ended in this frame's draw() left the text laid out before it: one more frame
    settle_ = working && !(animate_ || !progress_.empty());
}

ScreenRect Shell::subjectOnScreen() const {
    const Bounds box = demo_->subject(*this);
    if (!(box.lo.x <= box.hi.x && box.lo.y <= box.hi.y && box.lo.z <= box.hi.z)) return {};
    const ScreenRect screen{0, 0, double(width_), double(height_)};
    const point3& e = camera_.eye;
    if (glm::all(glm::greaterThanEqual(e, box.lo)) && glm::all(glm::lessThanEqual(e, box.hi)))
        return screen; // seen from inside: it is the whole view
    const glm::dmat4 raw =
        rad::clipFromWorld(camera_, double(width_) / height_, depthRangeFor(camera_, box));
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    const auto add = [&](const glm::dvec4& c) {
        const double px = (c.x / c.w + 1) / 2 * width_, py = (1 - c.y / c.w) / 2 * height_;
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    };
    // The box's twelve edges, each cut where it passes behind the eye
    const double nearW = 1e-6;
    for (int a = 0; a < 8; ++a)
        for (int axis = 0; axis < 3; ++axis) {
            if (a & (1 << axis)) continue;
            const int b = a | (1 << axis);
            const auto corner = [&](int k) {
                return point3(k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y,
                              k & 4 ? box.hi.z : box.lo.z);
            };
            glm::dvec4 p = raw * glm::dvec4(corner(a), 1), q = raw * glm::dvec4(corner(b), 1);
            if (p.w < nearW && q.w < nearW) continue;
            if (p.w < nearW) p = p + (q - p) * ((nearW - p.w) / (q.w - p.w));
            if (q.w < nearW) q = q + (p - q) * ((nearW - q.w) / (p.w - q.w));
            add(p), add(q);
        }
    if (x0 > x1) return {};
    // Not clipped to the screen: a subject reaching past an edge is framed whole (clipped, the
    // layout took demo 3's cube to end at 838 px where it was drawn to 893 px at 1024x768)
    return ScreenRect{x0, y0, x1 - x0, y1 - y0};
}

// The text panel: the step's title, then the demo's lines, each wrapped to `maxText` pixels of
// text; lines past `maxHeight` pixels are left out. Sets panelText_ and the panel's size,
// textPanelW_ and textPanelH_; returns how many of the items it shows whole.
int Shell::fillTextPanel(const std::vector<TextItem>& items, double maxText, double maxHeight,
                         double pad) {
    TextRenderer& t = *text_;
    panelText_.clear();
    double panelW = 0, panelH = 0;
    bool full = false;
    int shown = 0;
    for (const TextItem& it : items) {
        for (const std::string& l : wrapText(t, it.text, it.size, it.weight, maxText)) {
            const double lh = t.lineHeight(it.size);
            if (!panelText_.empty() && panelH + lh + 2 * pad > maxHeight) {
                full = true;
                break;
            }
            panelText_.push_back({l, it.size, it.colour, it.weight});
            panelW = std::max(panelW, t.width(l, it.size, it.weight));
            panelH += lh;
        }
        if (full) break;
        ++shown;
    }
    textPanelW_ = panelW + 2 * pad, textPanelH_ = panelH + 2 * pad;
    return shown;
}

std::vector<Shell::TextItem> Shell::panelItems() {
    const double s = uiScale(), least = minTextSize(); // (the text scale of `*` in both)
    std::vector<TextItem> items;
    if (step_) {
        std::string title = tr("Étape ", "Step ") + std::to_string(step_->number) + " — " +
                            tr(step_->titleFr, step_->titleEn);
        items.push_back({title, std::max(40 * s, least), titleColour, Weight::bold});
    }
    Overlay o;
    demo_->overlay(*this, o);
    for (const auto& line : o.lines) {
        if (line.style == Overlay::Style::formula)
            items.push_back({line.text, std::max(32 * s, least), formulaColour, Weight::regular});
        if (line.style == Overlay::Style::value)
            items.push_back({line.text, std::max(30 * s, least), valueColour, Weight::regular});
        if (line.style == Overlay::Style::note)
            items.push_back({line.text, std::max(26 * s, least), noteColour, Weight::regular});
    }
    return items;
}

// The text panel's widths tried, as fractions of the screen's width: wide and short (at most
// 62 % of the height), or a column beside the subject as tall as the hint below it allows; each
// keeps the largest place it took on this screen.
constexpr double textPanelWidths[Shell::textPanelShapes] = {0.6, 1.0, 0.45, 0.34};

void Shell::layOutFrame(bool capture) {
    const double s = uiScale(), margin = 24 * s, pad = 16 * s, gap = 12 * s;
    // The demos' panels (plots, legends, insets) grow with the smallest text, a little less than
    // it (their text never draws under it), but not with `*`: they leave the subject its room
    panelScale_ = std::max(s, minTextSize() / 33) / textScale_;
    TextRenderer& t = *text_;
    // Each place keeps the largest size it took on this screen (size and text scale): the
    // picture is framed once around it and does not jump when a stage or a language has fewer
    // lines (it moved by ~120 px between demo 2's stages)
    const std::array<double, 3> screen{double(width_), double(height_), textScale_};
    if (screen != reservedFor_)
        reservedFor_ = screen, reserved_ = {}, reservedHintW_ = reservedProgressW_ = 0,
        shapeKept_ = -1;
    std::vector<PanelRequest> requests;
    // The hint at the bottom left, a message at the bottom right
    const double hintSize = std::max(26 * s, minTextSize());
    hintW_ = t.width(hintText(), hintSize) + 2 * pad; // (its width kept too: it has a language)
    reservedHintW_ = std::max(reservedHintW_, hintW_);
    requests.push_back(
        {"hint", reservedHintW_, t.lineHeight(hintSize) + pad, {Corner::bottomLeft}, 1});
    const std::vector<Corner> lineCorners{Corner::bottomRight, Corner::topRight,
                                          Corner::bottomLeft};
    if (!capture && !message_.empty() && (messageUntil_ > now() || offscreen_))
        requests.push_back({"message", t.width(message_, hintSize) + 2 * pad,
                            t.lineHeight(hintSize) + pad, lineCorners, 1});
    // The progress line's place, once it showed, is kept on this screen (empty between two
    // pieces of work): the picture does not move each time work starts and ends
    if (!progress_.empty())
        reservedProgressW_ = std::max(reservedProgressW_, t.width(progress_, hintSize) + 2 * pad);
    if (reservedProgressW_ > 0)
        requests.push_back(
            {"progress", reservedProgressW_, t.lineHeight(hintSize) + pad, lineCorners, 1});
    // The demo's own panels, in 1080p pixels
    std::vector<PanelRequest> own;
    demo_->panels(*this, own);
    for (PanelRequest& r : own) {
        r.width *= panelScale_, r.height *= panelScale_;
        requests.push_back(r);
    }
    // The subject inside the projectors' safe area, 3 % of the screen on each side, unless it is
    // the whole view (seen from inside)
    const ScreenRect subject = subjectOnScreen();
    subjectWhole_ = subject.x == 0 && subject.y == 0 && subject.w == width_ && subject.h == height_;
    const ScreenRect before = layout_.subject;
    layout_ = reflowTextPanel(requests, subject, margin, pad, gap);
    const ScreenRect& now = layout_.subject;
    if (before.x != now.x || before.y != now.y || before.w != now.w || before.h != now.h)
        ++framingChanges_;
}

// The text panel goes first, at the top left, in the shape (textPanelWidths) that leaves the
// subject largest: a long panel over a wide screen, a column beside a tall subject. Leaves the
// chosen shape's lines in panelText_.
Layout Shell::reflowTextPanel(const std::vector<PanelRequest>& others, const ScreenRect& subject,
                              double margin, double pad, double gap) {
    const std::vector<TextItem> items = panelItems();
    const double safe = subjectWhole_ ? 0 : safeMargin, full = width_ - 2 * margin - 2 * pad;
    double hintH = 0;
    for (const PanelRequest& r : others)
        if (r.name == "hint") hintH = r.height + gap;
    const auto shape = [&](int k) {
        const double w = std::min(full, textPanelWidths[k] * width_ - 2 * pad);
        const double h = textPanelWidths[k] >= 0.6 ? 0.62 * height_ : height_ - 2 * margin - hintH;
        return fillTextPanel(items, w, h, pad);
    };
    // The shape that shows the most lines (every line, but for a text scale that does not fit);
    // then, on this screen's first frame, a narrower one only where it leaves the subject larger
    // by a pixel's worth or more. Later frames keep the shape chosen unless another shows more
    // lines: the picture is framed once, and does not move as the places kept grow.
    std::vector<Layout> layouts(textPanelShapes);
    std::array<int, textPanelShapes> shown{};
    int chosen = -1;
    for (int k = 0; k < textPanelShapes; ++k) {
        shown[size_t(k)] = shape(k);
        std::vector<PanelRequest> requests;
        if (!panelText_.empty()) {
            reserved_[k][0] = std::max(reserved_[k][0], textPanelW_);
            reserved_[k][1] = std::max(reserved_[k][1], textPanelH_);
            requests.push_back({"text", reserved_[k][0], reserved_[k][1], {Corner::topLeft}, 1});
        }
        requests.insert(requests.end(), others.begin(), others.end());
        layouts[size_t(k)] = layOut(width_, height_, margin, gap, subject, requests, safe);
        const double gain =
            chosen < 0
                ? 0
                : (layouts[size_t(k)].framing.scale - layouts[size_t(chosen)].framing.scale) *
                      std::max(subject.w, 1.0);
        if (chosen < 0 || shown[size_t(k)] > shown[size_t(chosen)] ||
            (shown[size_t(k)] == shown[size_t(chosen)] && gain > 1))
            chosen = k;
        if (panelText_.empty()) break; // no text panel: one shape is every shape
    }
    if (shapeKept_ >= 0 && shapeKept_ < textPanelShapes && !panelText_.empty() &&
        shown[size_t(shapeKept_)] >= shown[size_t(chosen)])
        chosen = shapeKept_;
    shapeKept_ = chosen;
    Layout best = std::move(layouts[size_t(chosen)]);
    shape(chosen);
    return best;
}

std::string Shell::hintText() const {
    return tr("h : aide   n / p : étapes   l : English", "h: help   n / p: steps   l: français");
}

std::string Shell::layoutReport() const {
    char buf[256];
    std::string out;
    std::snprintf(buf, sizeof buf, "size %d %d\n", width_, height_);
    out += buf;
    const ScreenRect& r = layout_.subject;
    if (r.empty())
        out += "subject none\n";
    else
        std::snprintf(buf, sizeof buf, "subject %.2f %.2f %.2f %.2f\n", r.x, r.y, r.w, r.h),
            out += buf;
    std::snprintf(buf, sizeof buf, "framing %.4f\n", layout_.framing.scale);
    out += buf;
    if (subjectWhole_) out += "subject-is-the-view\n"; // seen from inside: no safe area
    if (drawn_.x <= drawn_.z) { // what the painter drew in 3D, for the projected-extent check
        std::snprintf(buf, sizeof buf, "drawn %.2f %.2f %.2f %.2f\n", drawn_.x, drawn_.y,
                      drawn_.z - drawn_.x, drawn_.w - drawn_.y);
        out += buf;
    }
    for (const PlacedPanel& p : layout_.panels) {
        if (!p.shown()) {
            out += "overlay-left-out " + p.name + "\n"; // no room (text ×2 on a small screen)
            continue;
        }
        std::snprintf(buf, sizeof buf, "overlay %s %.2f %.2f %.2f %.2f\n", p.name.c_str(), p.rect.x,
                      p.rect.y, p.rect.w, p.rect.h);
        out += buf;
    }
    std::snprintf(buf, sizeof buf, "text-min %.3f\n", smallestText_);
    out += buf;
    double shellText = 1e300; // the smallest of the shell's own text: the panel's and the hint's
    for (const TextItem& it : panelText_) shellText = std::min(shellText, it.size);
    if (layout_.find("hint"))
        shellText = std::min(shellText, std::max(26 * uiScale(), minTextSize()));
    std::snprintf(buf, sizeof buf, "text-scaled-min %.3f\n", shellText);
    out += buf;
    out += "framing-changes " + std::to_string(framingChanges_) + "\n";
    for (const std::string& line : textShown()) out += "line " + line + "\n";
    for (const std::string& line : progressSeen_) out += "progress-seen " + line + "\n";
    return out;
}

std::string Shell::glyphReport() {
    std::u32string missing = text_->missingDrawn();
    const auto check = [&](const std::string& text, Weight weight) {
        for (char32_t c : text_->missingGlyphs(text, weight))
            if (missing.find(c) == std::u32string::npos) missing.push_back(c);
    };
    std::vector<KeyHelp> keys = demo_->keys(), shared = sharedKeys();
    keys.insert(keys.end(), shared.begin(), shared.end());
    for (const KeyHelp& k : keys)
        check(declaredKeyNames(k.keys, true) + declaredKeyNames(k.keys, false) + k.fr + k.en,
              Weight::regular);
    const Language shown = language_;
    for (Language l : {Language::fr, Language::en}) {
        language_ = l;
        Overlay o;
        demo_->overlay(*this, o);
        for (const Overlay::Line& line : o.lines) check(line.text, Weight::regular);
        check(hintText(), Weight::regular);
        if (step_) check(tr(step_->titleFr, step_->titleEn), Weight::bold);
        check("code : " + demo_->code(), Weight::regular);
    }
    language_ = shown;
    std::string out = "glyphs-missing";
    char buf[16];
    for (char32_t c : missing) std::snprintf(buf, sizeof buf, " U+%04X", unsigned(c)), out += buf;
    return out + "\n";
}

std::vector<std::string> Shell::textShown() const {
    std::vector<std::string> out;
    for (const TextItem& it : panelText_) out.push_back(it.text);
    if (layout_.find("message")) out.push_back(message_);
    if (layout_.find("progress") && !progress_.empty()) out.push_back(progress_);
    return out;
}

void Shell::drawOverlay(bool capture) {
    const double s = uiScale(), pad = 16 * s, margin = 24 * s;
    Painter& p = *painter_;
    TextRenderer& t = *text_;
    p.begin2D(width_, height_);
    const Rgba plate = subjectWhole_ ? panelOverPicture : panelColour;

    // The step's title and the demo's lines, where the layout put them.
    if (const PlacedPanel* panel = layout_.find("text")) {
        const ScreenRect& r = panel->rect; // the place kept for it; the plate as large as the text
        p.rect(r.x, r.y, std::min(r.w, textPanelW_), std::min(r.h, textPanelH_), plate);
        double y = r.y + pad;
        for (const TextItem& it : panelText_) {
            t.add(it.text, r.x + pad, y + t.ascent(it.size), it.size, it.colour, it.weight);
            y += t.lineHeight(it.size);
        }
    }
    // The hint, and a message.
    const double hintSize = std::max(26 * s, minTextSize());
    if (const PlacedPanel* panel = layout_.find("hint")) {
        const ScreenRect& r = panel->rect;
        p.rect(r.x, r.y, std::min(r.w, hintW_), r.h, plate);
        t.add(hintText(), r.x + pad, r.y + pad / 2 + t.ascent(hintSize), hintSize, noteColour);
    }
    if (const PlacedPanel* panel = layout_.find("message"); panel && !capture) {
        const ScreenRect& r = panel->rect;
        p.rect(r.x, r.y, r.w, r.h, plate);
        t.add(message_, r.x + pad, r.y + pad / 2 + t.ascent(hintSize), hintSize, valueColour);
    }

    if (const PlacedPanel* panel = layout_.find("progress"); panel && !progress_.empty()) {
        const ScreenRect& r = panel->rect;
        p.rect(r.x, r.y, r.w, r.h, plate);
        t.add(progress_, r.x + pad, r.y + pad / 2 + t.ascent(hintSize), hintSize, formulaColour);
        if ((progressSeen_.empty() || progressSeen_.back() != progress_) &&
            progressSeen_.size() < 100)
            progressSeen_.push_back(progress_);
    }

    // The help: every key, the demo's first.
    if (help_) {
        std::vector<KeyHelp> keys = demo_->keys();
        std::vector<KeyHelp> shared = sharedKeys();
        keys.insert(keys.end(), shared.begin(), shared.end());
        double size = 30 * s, keyW = 0, textW = 0;
        std::string heading = tr("Touches", "Keys");
        for (KeyHelp& k : keys) k.keys = declaredKeyNames(k.keys, language_ == Language::fr);
        for (const KeyHelp& k : keys) {
            keyW = std::max(keyW, t.width(k.keys, size, Weight::bold));
            textW = std::max(textW, t.width(tr(k.fr, k.en), size));
        }
        // The last line: where the step lives in the library, one hop from the window to the code
        const std::string code =
            demo_->code().empty() ? "" : tr("code : ", "code: ") + demo_->code();
        const double codeW = code.empty() ? 0 : t.width(code, size);
        double lh = t.lineHeight(size), w = std::max(keyW + 40 * s + textW, codeW) + 2 * pad;
        double h = lh * double(keys.size() + 1 + (code.empty() ? 0 : 1)) + 2 * pad;
        double f = std::min({1.0, (width_ - 2 * margin) / w, (height_ - 2 * margin) / h});
        f = std::max(f, std::min(1.0, minTextSize() / size)); // never below the smallest text
        size *= f, lh *= f, w *= f, h *= f, keyW *= f;
        double x = (width_ - w) / 2, top = (height_ - h) / 2;
        p.rect(x, top, w, h, Rgba(0.02f, 0.03f, 0.05f, 0.9f));
        p.frame(x, top, w, h, noteColour, std::max(1.0, 2 * s));
        double yy = top + pad * f + t.ascent(size);
        t.add(heading, x + pad * f, yy, size, titleColour, Weight::bold);
        for (const KeyHelp& k : keys) {
            yy += lh;
            t.add(k.keys, x + pad * f, yy, size, formulaColour, Weight::bold);
            t.add(tr(k.fr, k.en), x + pad * f + keyW + 40 * s * f, yy, size, valueColour);
        }
        if (!code.empty()) t.add(code, x + pad * f, yy + lh, size, noteColour);
    }
    p.flush({false, false});
    t.flush(width_, height_);
}

std::vector<std::pair<std::string, double>> Shell::values() const {
    std::vector<std::pair<std::string, double>> v;
    demo_->values(*this, v);
    return v;
}

bool Shell::open(const std::string& path) {
    return demo_->open(*this, path);
}

std::string Shell::nextScreenshotName() const {
    for (int n = 1;; ++n) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "-%03d.png", n);
        std::string name = program_ + buf;
        if (!std::filesystem::exists(name)) return name;
    }
}

} // namespace rad
