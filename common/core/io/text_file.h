// Reading a text input (a scene, its materials): regular files only, and no more than a limit.
#pragma once

#include <cstdint>
#include <string>

namespace rad {

// The largest text input read, in bytes (1 GiB): a scene's OBJ text and its parse fit in memory.
constexpr std::uintmax_t maxTextFileBytes = std::uintmax_t(1) << 30;

// Reads the whole file. A missing path, a directory, a device, a FIFO or a socket (anything
// that is not a regular file, after following links), an unreadable file, or one larger than
// `limit` bytes is an InputError naming the path and `what` ("scene file", "material library").
std::string readTextFile(const std::string& path, const std::string& what,
                         std::uintmax_t limit = maxTextFileBytes);

} // namespace rad
