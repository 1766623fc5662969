// The encoding policy: text that leaves the program (JSON, messages, overlays) is UTF-8.
// Names read from files are bytes; they are checked here where they enter. Text is read one
// character (code point) at a time, never one byte at a time, so that a message, an overlay line
// or a quoted --keys excerpt is valid UTF-8 whatever bytes the user typed.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rad {

// One character of a UTF-8 text: its code point and the bytes it takes. An ill-formed byte (a
// stray continuation, a truncated or overlong sequence, a surrogate, above U+10FFFF) is a
// character of one byte with valid = false.
struct Utf8Char {
    char32_t code = 0;
    std::size_t bytes = 1;
    bool valid = true;
};

// The character that starts at byte `at` (< text.size()).
Utf8Char utf8CharAt(std::string_view text, std::size_t at);

// Offset of the first byte that does not start a well-formed UTF-8 sequence, or npos when the
// text is valid.
std::size_t invalidUtf8At(std::string_view text);

// True when the whole text is well-formed UTF-8.
bool validUtf8(std::string_view text);

// The text with every ill-formed byte replaced by U+FFFD (the replacement character).
std::string sanitizeUtf8(std::string_view text);

// The text as one may quote it in a message: valid UTF-8, ill-formed bytes and control characters
// written \xHH, at most `maxChars` characters (then cut, ending with "…").
std::string quotableUtf8(std::string_view text, std::size_t maxChars = 40);

// A message as it is printed on one line of stderr: the whole text, ill-formed bytes and control
// characters (a newline in a file name, an escape sequence) written \xHH. Every refusal and
// warning of the radiosity command passes through it where it is printed.
std::string messageLine(std::string_view text);

} // namespace rad
