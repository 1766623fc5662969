// Text as the shell shows and prints it: UTF-8, read one character (code point) at a time, never
// one byte at a time, so that a message, an overlay line or a quoted --keys excerpt is always
// valid UTF-8 whatever bytes the user typed.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rad {

// One character of a UTF-8 text: its code point and the bytes it takes. An invalid byte (a
// stray continuation, a truncated or overlong sequence, a surrogate, above U+10FFFF) is a
// character of one byte with valid = false.
struct Utf8Char {
    char32_t code = 0;
    std::size_t bytes = 1;
    bool valid = true;
};

// The character that starts at byte `at` (< text.size()).
Utf8Char utf8CharAt(std::string_view text, std::size_t at);

// The text with every invalid byte replaced by U+FFFD: valid UTF-8, to show or print.
std::string validUtf8(std::string_view text);

// The text as one may quote it in a message: valid UTF-8, invalid bytes and control characters
// written \xHH, at most `maxChars` characters (then cut, ending with "…").
std::string quotableUtf8(std::string_view text, std::size_t maxChars = 40);

} // namespace rad
