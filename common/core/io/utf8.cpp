#include "core/io/utf8.h"

#include <cstdio>

namespace rad {

Utf8Char utf8CharAt(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
    const unsigned char lead = byte(0);
    if (lead < 0x80) return {lead, 1, true};
    // The lead byte gives the length; the smallest code point of that length rules out overlongs
    std::size_t length = 0;
    char32_t code = 0, smallest = 0;
    if ((lead & 0xE0) == 0xC0)
        length = 2, code = lead & 0x1F, smallest = 0x80;
    else if ((lead & 0xF0) == 0xE0)
        length = 3, code = lead & 0x0F, smallest = 0x800;
    else if ((lead & 0xF8) == 0xF0)
        length = 4, code = lead & 0x07, smallest = 0x10000;
    else
        return {lead, 1, false};
    if (at + length > text.size()) return {lead, 1, false};
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(k) & 0xC0) != 0x80) return {lead, 1, false};
        code = (code << 6) | (byte(k) & 0x3F);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        return {lead, 1, false};
    return {code, length, true};
}

std::size_t invalidUtf8At(std::string_view text) {
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Char c = utf8CharAt(text, i);
        if (!c.valid) return i;
        i += c.bytes;
    }
    return std::string_view::npos;
}

bool validUtf8(std::string_view text) {
    return invalidUtf8At(text) == std::string_view::npos;
}

std::string sanitizeUtf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Char c = utf8CharAt(text, i);
        if (c.valid)
            out.append(text.substr(i, c.bytes));
        else
            out += "\xEF\xBF\xBD"; // U+FFFD, the replacement character
        i += c.bytes;
    }
    return out;
}

std::string quotableUtf8(std::string_view text, std::size_t maxChars) {
    std::string out;
    std::size_t chars = 0, i = 0;
    for (; i < text.size() && chars < maxChars; ++chars) {
        const Utf8Char c = utf8CharAt(text, i);
        if (!c.valid || c.code < 0x20 || c.code == 0x7F) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(text[i]));
            out += hex;
        } else {
            out.append(text.substr(i, c.bytes));
        }
        i += c.bytes;
    }
    if (i < text.size()) out += "…";
    return out;
}

std::string messageLine(std::string_view text) {
    return quotableUtf8(text, text.size());
}

} // namespace rad
