// The encoding policy: text that leaves the program (JSON, messages, overlays) is UTF-8.
// Names read from files are bytes; they are checked here where they enter.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rad {

// Offset of the first byte that does not start a well-formed UTF-8 sequence (overlong forms,
// surrogates and code points above U+10FFFF are ill-formed), or npos when the text is valid.
std::size_t invalidUtf8At(std::string_view text);

// True when the whole text is well-formed UTF-8.
bool validUtf8(std::string_view text);

// The text with every ill-formed sequence replaced by U+FFFD (the replacement character).
std::string sanitizeUtf8(std::string_view text);

} // namespace rad
