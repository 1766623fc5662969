#include "shell/common/shell.h"

#include "core/base/error.h"
#include "core/display/camera_matrices.h"
#include "core/io/utf8.h"
#include "gl/gl.h"
#include "shell/common/key_string.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace rad {

namespace {

const Rgba titleColour{1, 1, 1}, formulaColour{1.0f, 0.88f, 0.55f}, valueColour{0.85f, 0.95f, 1.0f},
    noteColour{0.72f, 0.74f, 0.78f}, panelColour{0.0f, 0.0f, 0.0f, 0.62f};
const Rgb background{0.085, 0.095, 0.115};

std::string superscript(int n) {
    static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string s = n < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
    return s;
}

} // namespace

double App::uiScale() const {
    return std::min(height_ / 1080.0, width_ / 1920.0);
}

std::string App::number(double v, int digits) const {
    char buf[64];
    if (!std::isfinite(v)) return v != v ? "NaN" : v > 0 ? "∞" : "−∞";
    double a = std::abs(v);
    std::string s;
    if (a == 0 || (a >= 1e-3 && a < 1e5)) {
        int decimals =
            a == 0 ? digits - 1 : std::max(0, digits - 1 - int(std::floor(std::log10(a))));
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

glm::dmat4 App::clipFromWorld(const Bounds& scene) const {
    return rad::clipFromWorld(camera_, double(width_) / height_, depthRangeFor(camera_, scene));
}

void App::label(const point3& at, const std::string& utf8, const Rgba& colour, double size) {
    const std::string t = sanitizeUtf8(utf8);
    vec2 px;
    if (!painter_->toPixels(at, px)) return;
    double s = size * uiScale();
    text_->add(t, px.x - text_->width(t, s) / 2, px.y + text_->ascent(s) / 2, s, colour);
}

Shell::Shell(std::unique_ptr<Demo> demo, std::string program, Language language, bool offscreen)
    : demo_(std::move(demo)), program_(std::move(program)) {
    language_ = language;
    offscreen_ = offscreen;
    step_ = findCourseStep(demo_->courseStep());
}

Shell::~Shell() = default;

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

void Shell::start(int width, int height) {
    resize(width, height);
    painter_ = std::make_unique<Painter>();
    text_ = std::make_unique<TextRenderer>();
    demo_->setup(*this);
    demo_->reset(*this);
}

void Shell::resize(int width, int height) {
    width_ = std::max(width, 1);
    height_ = std::max(height, 1);
}

void Shell::render() {
    glViewport(0, 0, width_, height_);
    glClearColor(float(background.r), float(background.g), float(background.b), 1);
    glClearDepth(1);
    glClearStencil(0);
    glDepthMask(GL_TRUE);
    glStencilMask(0xff);
    // Stencil too, though no demo uses it: llvmpipe keeps depth and stencil in one 32-bit word,
    // and clearing both is a plain fill where depth alone is a masked rewrite of every word
    // (measured: 2.4 ms -> 1.0 ms a frame at 1280x720, bench_large_scene_display).
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    painter_->begin3D(clipFromWorld(Bounds{{-1, -1, -1}, {1, 1, 1}}), width_, height_);
    demo_->draw(*this);
    painter_->flush();
    text_->flush(width_, height_);
    drawOverlay();
}

std::vector<KeyHelp> Shell::sharedKeys() const {
    return {
        {"espace", "étape suivante de la démonstration", "next stage of the demo"},
        {"r", "revenir au début", "reset"},
        {"n / p", "étape suivante / précédente du cours", "next / previous course step"},
        {"s", "capture d’écran (PNG)", "screenshot (PNG)"},
        {"f", "plein écran", "full screen"},
        {"l", "English", "français"},
        {"h", "afficher / masquer l’aide", "show / hide this help"},
        {"q, Échap", "quitter", "quit"},
        {tr("glisser", "drag"), "tourner autour de la scène", "orbit the scene"},
        {tr("molette, clic droit", "wheel, right drag"), "rapprocher / éloigner", "zoom in / out"},
    };
}

void Shell::drawOverlay() {
    const double s = uiScale(), margin = 24 * s, pad = 16 * s;
    Painter& p = *painter_;
    TextRenderer& t = *text_;
    p.begin2D(width_, height_);

    // The step's title, then the demo's lines.
    struct Item {
        std::string text;
        double size;
        Rgba colour;
        Weight weight;
    };
    std::vector<Item> items;
    if (step_) {
        std::string title = tr("Étape ", "Step ") + std::to_string(step_->number) + " — " +
                            tr(step_->titleFr, step_->titleEn);
        items.push_back({title, 40, titleColour, Weight::bold});
    }
    Overlay o;
    demo_->overlay(*this, o);
    for (const auto& line : o.lines) {
        if (line.style == Overlay::Style::formula)
            items.push_back({line.text, 32, formulaColour, Weight::regular});
        if (line.style == Overlay::Style::value)
            items.push_back({line.text, 30, valueColour, Weight::regular});
        if (line.style == Overlay::Style::note)
            items.push_back({line.text, 26, noteColour, Weight::regular});
    }
    // Shrink the block (never below what fits) when a line is wider than the window.
    double widest = 0;
    for (const Item& it : items)
        widest = std::max(widest, t.width(it.text, it.size * s, it.weight));
    double fit = widest > 0 ? std::min(1.0, (width_ - 2 * margin - 2 * pad) / widest) : 1;
    double y = margin + pad, boxW = widest * fit + 2 * pad, boxH = 0;
    for (const Item& it : items) boxH += t.lineHeight(it.size * s * fit);
    if (!items.empty()) p.rect(margin, margin, boxW, boxH + 2 * pad, panelColour);
    for (const Item& it : items) {
        double size = it.size * s * fit;
        t.add(it.text, margin + pad, y + t.ascent(size), size, it.colour, it.weight);
        y += t.lineHeight(size);
    }

    // The hint at the bottom left, and a message at the bottom right.
    double hintSize = 26 * s;
    std::string hint = tr("h : aide   n / p : étape suivante / précédente   l : English",
                          "h: help   n / p: next / previous step   l: français");
    double baseline = height_ - margin - t.lineHeight(hintSize) * 0.3;
    p.rect(margin, baseline - t.ascent(hintSize) - pad / 2, t.width(hint, hintSize) + 2 * pad,
           t.lineHeight(hintSize) + pad, panelColour);
    t.add(hint, margin + pad, baseline, hintSize, noteColour);
    if (!message_.empty() && (messageUntil_ > now() || offscreen_)) {
        double w = t.width(message_, hintSize);
        p.rect(width_ - margin - w - 2 * pad, baseline - t.ascent(hintSize) - pad / 2, w + 2 * pad,
               t.lineHeight(hintSize) + pad, panelColour);
        t.add(message_, width_ - margin - w - pad, baseline, hintSize, valueColour);
    }

    // The help: every key, the demo's first.
    if (help_) {
        std::vector<KeyHelp> keys = demo_->keys();
        std::vector<KeyHelp> shared = sharedKeys();
        keys.insert(keys.end(), shared.begin(), shared.end());
        double size = 30 * s, keyW = 0, textW = 0;
        std::string heading = tr("Touches", "Keys");
        for (const KeyHelp& k : keys) {
            keyW = std::max(keyW, t.width(k.keys, size, Weight::bold));
            textW = std::max(textW, t.width(tr(k.fr, k.en), size));
        }
        double lh = t.lineHeight(size), w = keyW + 40 * s + textW + 2 * pad;
        double h = lh * double(keys.size() + 1) + 2 * pad;
        double f = std::min({1.0, (width_ - 2 * margin) / w, (height_ - 2 * margin) / h});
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
    }
    p.flush({false, false});
    t.flush(width_, height_);
}

ShellAction Shell::key(int k) {
    keyUnused_ = false;
    switch (k) {
    case 'h':
        help_ = !help_;
        return ShellAction::none;
    case ' ':
        demo_->step(*this);
        return ShellAction::none;
    case 'r':
        demo_->reset(*this);
        return ShellAction::none;
    case 's':
        return ShellAction::screenshot;
    case 'f':
        return ShellAction::fullScreen;
    case 'n':
        return ShellAction::nextStep;
    case 'p':
        return ShellAction::previousStep;
    case 'l':
        language_ = language_ == Language::fr ? Language::en : Language::fr;
        return ShellAction::none;
    case key::escape:
        if (demo_->cancel(*this)) return ShellAction::none; // long work stopped, not the program
        return ShellAction::quit;
    case 'q':
        return ShellAction::quit;
    default:
        keyUnused_ = !demo_->key(*this, k);
        return ShellAction::none;
    }
}

void Shell::mouseDown(int button, int x, int y) {
    dragButton_ = button;
    pressX_ = lastX_ = x;
    pressY_ = lastY_ = y;
    dragged_ = false;
}

void Shell::mouseUp(int button, int x, int y) {
    if (button == 0 && dragButton_ == 0 && !dragged_) demo_->click(*this, x, y);
    dragButton_ = -1;
}

void Shell::mouseMove(int x, int y) {
    if (dragButton_ < 0) return;
    int dx = x - lastX_, dy = y - lastY_;
    if (std::abs(x - pressX_) + std::abs(y - pressY_) > 3) dragged_ = true;
    lastX_ = x, lastY_ = y;
    if (!dragged_) return;
    if (dragButton_ == 0) orbit(camera_, -dx * 0.008, dy * 0.008);
    if (dragButton_ == 2) zoom(camera_, std::exp(dy * 0.005));
}

void Shell::wheel(int clicks) {
    zoom(camera_, std::pow(0.9, clicks));
}

std::vector<ShellAction> Shell::replay(const std::string& keys) {
    // Every token is read and checked before the first one runs
    const std::vector<KeyEvent> events = parseKeyString(keys);
    const auto fail = [&](const KeyEvent& e, const std::string& why) {
        throw InputError(keyStringError(keys, e.at, why));
    };
    // A quit ends the replay: a key after it would never run
    for (size_t e = 0; e + 1 < events.size(); ++e)
        if (events[e].kind == KeyEvent::Kind::key &&
            (events[e].key == 'q' || events[e].key == key::escape))
            fail(events[e + 1], "'" + events[e + 1].shown + "' comes after the quit key '" +
                                    events[e].shown + "': it would never run");
    std::vector<ShellAction> actions;
    for (const KeyEvent& e : events) {
        switch (e.kind) {
        case KeyEvent::Kind::orbit:
            mouseDown(0, 0, 0);
            mouseMove(e.x, e.y);
            mouseUp(0, e.x, e.y);
            continue;
        case KeyEvent::Kind::click:
            mouseDown(0, e.x, e.y);
            mouseUp(0, e.x, e.y);
            continue;
        case KeyEvent::Kind::zoom:
            wheel(e.x);
            continue;
        case KeyEvent::Kind::key:
            break;
        }
        const ShellAction a = e.key < 0 ? ShellAction::none : key(e.key);
        if (e.key < 0 || keyUnused_)
            fail(e, "key '" + e.shown + "' does nothing in this demo (h lists its keys)");
        if (a != ShellAction::none) actions.push_back(a);
    }
    return actions;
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
