#include "shell/common/key_string.h"

#include "core/base/error.h"
#include "core/io/utf8.h"
#include "shell/common/demo.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string_view>

namespace rad {

namespace {

constexpr std::size_t excerptChars = 12; // characters quoted on each side of a fault
constexpr int maxPixels = 100000;        // |dx|, |dy|, |x|, |y| of a drag or a click
constexpr int maxWheelClicks = 100;      // |n| of one <zoom:n>

// A whole number in [-limit, limit], nothing else (no sign '+', no fraction, no space).
bool wholeNumber(std::string_view text, int limit, int& value) {
    const char* end = text.data() + text.size();
    auto [stop, error] = std::from_chars(text.data(), end, value);
    return error == std::errc() && stop == end && !text.empty() && value >= -limit &&
           value <= limit;
}

// "a,b": two whole numbers.
bool numberPair(std::string_view text, int limit, int& a, int& b) {
    const std::size_t comma = text.find(',');
    return comma != std::string_view::npos && wholeNumber(text.substr(0, comma), limit, a) &&
           wholeNumber(text.substr(comma + 1), limit, b);
}

} // namespace

std::string keyStringError(const std::string& keys, std::size_t at, const std::string& why) {
    // Count the characters before the fault, keeping where the last few of them start
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < at && i < keys.size(); i += utf8CharAt(keys, i).bytes)
        starts.push_back(i);
    const std::size_t before = std::min(starts.size(), excerptChars);
    const std::size_t from = before < starts.size() ? starts[starts.size() - before] : 0;
    const std::string excerpt =
        (from > 0 ? "…" : "") +
        quotableUtf8(std::string_view(keys).substr(from), before + 1 + excerptChars);
    return "--keys, character " + std::to_string(starts.size() + 1) + " (\"" + excerpt +
           "\"): " + why;
}

std::vector<KeyEvent> parseKeyString(const std::string& keys) {
    std::vector<KeyEvent> events;
    for (std::size_t i = 0; i < keys.size();) {
        KeyEvent e;
        e.at = i;
        const auto fail = [&](const std::string& why) {
            throw InputError(keyStringError(keys, e.at, why));
        };
        if (keys[i] != '<') {
            // One character, one key: the demos' keys are ASCII; any other character is one
            // no demo uses (the shell says so when it replays it)
            const Utf8Char c = utf8CharAt(keys, i);
            if (!c.valid)
                fail("byte " + quotableUtf8(std::string_view(keys).substr(i, 1)) +
                     " is not UTF-8 text");
            e.key = c.code < 0x80 ? int(c.code) : -1;
            e.shown =
                c.code == ' ' ? "<space>" : quotableUtf8(std::string_view(keys).substr(i, c.bytes));
            i += c.bytes;
            events.push_back(e);
            continue;
        }
        const std::size_t end = keys.find('>', i);
        if (end == std::string::npos)
            fail("'<' is never closed (a token is <name> or <name:values>)");
        const std::string_view token = std::string_view(keys).substr(i + 1, end - i - 1);
        e.shown = '<';
        e.shown += quotableUtf8(token);
        e.shown += '>';
        i = end + 1;
        const std::size_t colon = token.find(':');
        const std::string_view name = token.substr(0, colon);
        const std::string_view args =
            colon == std::string_view::npos ? std::string_view() : token.substr(colon + 1);
        if (name == "orbit" || name == "click") {
            e.kind = name == "orbit" ? KeyEvent::Kind::orbit : KeyEvent::Kind::click;
            if (!numberPair(args, maxPixels, e.x, e.y))
                fail(e.shown + " needs two whole numbers of pixels and nothing else: <" +
                     std::string(name) + ":x,y>, each within ±" + std::to_string(maxPixels));
        } else if (name == "zoom") {
            e.kind = KeyEvent::Kind::zoom;
            if (!wholeNumber(args, maxWheelClicks, e.x))
                fail(
                    e.shown +
                    " needs a whole number of wheel clicks and nothing else: <zoom:n>, n within ±" +
                    std::to_string(maxWheelClicks));
        } else {
            static const std::pair<std::string_view, int> named[] = {
                {"left", key::left},  {"right", key::right}, {"up", key::up},
                {"down", key::down},  {"pgup", key::pageUp}, {"pgdn", key::pageDown},
                {"esc", key::escape}, {"space", ' '},        {"enter", key::enter}};
            for (auto [n, code] : named)
                if (name == n) e.key = code;
            if (!e.key)
                fail("unknown token " + e.shown +
                     " (use <left> <right> <up> <down> <pgup> <pgdn> <esc> <space> <enter> "
                     "<orbit:dx,dy> "
                     "<zoom:n> <click:x,y>)");
            if (colon != std::string_view::npos)
                fail(e.shown + " takes no value: <" + std::string(name) + ">");
        }
        events.push_back(e);
    }
    return events;
}

namespace {

struct NamedKey {
    std::string_view token; // in a declaration, without the brackets
    int code;               // -1: the mouse, no key
    const char *fr, *en;
};

constexpr NamedKey namedKeys[] = {
    {"left", key::left, "←", "←"},
    {"right", key::right, "→", "→"},
    {"up", key::up, "↑", "↑"},
    {"down", key::down, "↓", "↓"},
    {"pgup", key::pageUp, "Pg préc", "PgUp"},
    {"pgdn", key::pageDown, "Pg suiv", "PgDn"},
    {"esc", key::escape, "Échap", "Esc"},
    {"space", ' ', "espace", "space"},
    {"enter", key::enter, "Entrée", "Enter"},
    {"click", -1, "clic", "click"},
    {"drag", -1, "glisser", "drag"},
    {"wheel", -1, "molette, clic droit", "wheel, right drag"},
};

std::vector<std::string_view> tokensOf(const std::string& declaration) {
    std::vector<std::string_view> out;
    std::string_view rest = declaration;
    while (!rest.empty()) {
        const std::size_t space = rest.find(' ');
        out.push_back(rest.substr(0, space));
        if (space == std::string_view::npos) break;
        rest.remove_prefix(space + 1);
    }
    return out;
}

// The entry of a token: a named one, or a printable ASCII character (code = the character).
NamedKey lookUp(std::string_view token, const std::string& declaration) {
    if (token.size() == 1 && token[0] > ' ' && token[0] < 0x7f)
        return {token, token[0], nullptr, nullptr};
    if (token.size() > 2 && token.front() == '<' && token.back() == '>')
        for (const NamedKey& k : namedKeys)
            if (k.token == token.substr(1, token.size() - 2)) return k;
    throw std::logic_error("key declaration \"" + declaration + "\": '" + std::string(token) +
                           "' is no key (a printable ASCII character or <left>, <space>, …)");
}

bool isArrow(int code) {
    return code >= key::left && code <= key::down;
}

} // namespace

std::vector<int> declaredKeyCodes(const std::string& declaration) {
    std::vector<int> codes;
    for (std::string_view t : tokensOf(declaration))
        if (const NamedKey k = lookUp(t, declaration); k.code >= 0) codes.push_back(k.code);
    return codes;
}

std::string keyName(int code, bool french) {
    for (const NamedKey& k : namedKeys)
        if (k.code == code) return french ? k.fr : k.en;
    if (code > ' ' && code < 0x7f) return std::string(1, char(code));
    return "?";
}

std::string declaredKeyNames(const std::string& declaration, bool french) {
    std::string out;
    bool arrows = true; // arrows alone read "← →"; anything else "+ / -"
    for (std::string_view t : tokensOf(declaration))
        arrows = arrows && isArrow(lookUp(t, declaration).code);
    for (std::string_view t : tokensOf(declaration)) {
        const NamedKey k = lookUp(t, declaration);
        if (!out.empty()) out += arrows ? " " : " / ";
        out += k.fr ? (french ? k.fr : k.en) : std::string(t);
    }
    return out;
}

} // namespace rad
