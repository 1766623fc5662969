#include "core/io/text_file.h"

#include "core/base/error.h"
#include "core/io/input_files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace rad {

namespace {

std::string sizeInWords(std::uintmax_t bytes) {
    char buf[64];
    if (bytes >= (std::uintmax_t(1) << 30))
        std::snprintf(buf, sizeof buf, "%.1f GiB", double(bytes) / double(1 << 30));
    else if (bytes >= (std::uintmax_t(1) << 20))
        std::snprintf(buf, sizeof buf, "%.1f MiB", double(bytes) / double(1 << 20));
    else
        std::snprintf(buf, sizeof buf, "%ju bytes", bytes);
    return buf;
}

} // namespace

std::string readTextFile(const std::string& path, const std::string& what, std::uintmax_t limit) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::file_status st = fs::status(path, ec);
    if (st.type() == fs::file_type::not_found) throw InputError(path + ": " + what + " not found");
    if (ec) throw InputError(path + ": cannot open " + what + ": " + ec.message());
    if (st.type() == fs::file_type::directory)
        throw InputError(path + ": is a directory, not a " + what);
    // Devices never end (/dev/zero) and a FIFO blocks until a writer comes: regular files only.
    if (st.type() != fs::file_type::regular)
        throw InputError(path + ": is not a regular file (a device, FIFO or socket), not a " +
                         what);
    std::uintmax_t size = fs::file_size(path, ec);
    auto tooLarge = [&](const std::string& sizeText) {
        return InputError(path + ": " + what + " of " + sizeText + " is larger than the limit of " +
                          sizeInWords(limit));
    };
    if (!ec && size > limit) throw tooLarge(sizeInWords(size));
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(path + ": cannot open " + what + ": " + std::strerror(errno));
    noteInputFile(path, what); // no output of this run may replace it
    // Read at most limit + 1 bytes: the file may have grown since its size was taken.
    std::string text;
    char buf[1 << 16];
    for (;;) {
        std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
        text.append(buf, n);
        if (text.size() > limit) throw tooLarge("more than " + sizeInWords(limit));
        if (n < sizeof buf) break;
    }
    if (std::ferror(f.get()))
        throw InputError(path + ": read error in " + what + ": " + std::strerror(errno));
    return text;
}

} // namespace rad
