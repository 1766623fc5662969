#include "core/io/text_parse.h"

#include "core/base/error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace rad {

namespace {
InputError bad(const std::string& option, const std::string& text, const std::string& expected) {
    return InputError(option + ": expected " + expected + ", got '" + text + "'");
}

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> parts(1);
    for (char c : text) {
        if (c == sep)
            parts.emplace_back();
        else
            parts.back() += c;
    }
    return parts;
}
} // namespace

double parseNumber(const std::string& text, const std::string& option) {
    const char* s = text.c_str();
    char* end = nullptr;
    errno = 0;
    double x = std::strtod(s, &end);
    // An underflow (1e-320) is a finite number, subnormal or zero; only an overflow is refused
    const bool overflow = errno == ERANGE && std::fabs(x) > 1;
    if (text.empty() || end == s || *end != '\0' || !std::isfinite(x) || overflow)
        throw bad(option, text, "a finite number");
    return x;
}

long parseInteger(const std::string& text, const std::string& option, long lo, long hi) {
    const char* s = text.c_str();
    char* end = nullptr;
    errno = 0;
    long x = std::strtol(s, &end, 10);
    std::string range =
        "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (text.empty() || end == s || *end != '\0' || errno == ERANGE || x < lo || x > hi)
        throw bad(option, text, range);
    return x;
}

vec3 parseVector3(const std::string& text, const std::string& option) {
    auto parts = split(text, ',');
    if (parts.size() != 3) throw bad(option, text, "three numbers x,y,z");
    vec3 v;
    for (int i = 0; i < 3; ++i) {
        try {
            v[i] = parseNumber(parts[size_t(i)], option);
        } catch (const InputError&) {
            throw bad(option, text, "three finite numbers x,y,z");
        }
    }
    return v;
}

ImageSize parseImageSize(const std::string& text, const std::string& option, int maxSide) {
    auto parts = split(text, 'x');
    std::string expected = "a size WxH with 1 <= W, H <= " + std::to_string(maxSide);
    if (parts.size() != 2) throw bad(option, text, expected);
    ImageSize s;
    try {
        s.width = int(parseInteger(parts[0], option, 1, maxSide));
        s.height = int(parseInteger(parts[1], option, 1, maxSide));
    } catch (const InputError&) {
        throw bad(option, text, expected);
    }
    return s;
}

} // namespace rad
