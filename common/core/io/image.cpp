#include "core/io/image.h"

#include "core/base/error.h"
#include "core/io/input_files.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rad {

void Image8::flipRows() {
    size_t row = size_t(width) * 4;
    std::vector<std::uint8_t> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        std::uint8_t* a = &rgba[size_t(y) * row];
        std::uint8_t* b = &rgba[size_t(height - 1 - y) * row];
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
}

namespace {
void appendBytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}
} // namespace

std::string pngBytes(const Image8& image) {
    std::string bytes;
    if (!stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 4,
                                image.rgba.data(), image.width * 4))
        throw InputError("PNG encoding failed");
    return bytes;
}

void writePng(const std::string& path, const Image8& image) {
    OutputSet one;
    const size_t slot = one.add("", path);
    one.stage(slot, pngBytes(image));
    one.commit();
}

Image8 readPng(const std::string& path) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data)
        throw InputError(path + ": cannot read PNG (" + std::string(stbi_failure_reason()) + ")");
    Image8 img(w, h);
    std::memcpy(img.rgba.data(), data, img.rgba.size());
    stbi_image_free(data);
    return img;
}

// PFM: "PF\n<w> <h>\n<scale>\n" then float RGB rows bottom to top; negative scale = little endian.
std::string pfmBytes(const ImageF& image) {
    std::ostringstream os;
    os << "PF\n" << image.width << ' ' << image.height << "\n-1.0\n";
    std::string bytes = os.str();
    size_t row = size_t(image.width) * 3;
    for (int y = image.height - 1; y >= 0; --y)
        bytes.append(reinterpret_cast<const char*>(&image.rgb[size_t(y) * row]),
                     row * sizeof(float));
    return bytes;
}

void writePfm(const std::string& path, const ImageF& image) {
    OutputSet one;
    const size_t slot = one.add("", path);
    one.stage(slot, pfmBytes(image));
    one.commit();
}

namespace {

// The size of a PFM input, checked as every input is (core/io/text_file.h): a regular file
// after links; a device never ends and a FIFO blocks, so neither is opened.
std::uintmax_t pfmFileSize(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (st.type() == fs::file_type::not_found) throw InputError(path + ": PFM image not found");
    if (ec) throw InputError(path + ": cannot open PFM image: " + ec.message());
    if (st.type() == fs::file_type::directory)
        throw InputError(path + ": is a directory, not a PFM image");
    if (st.type() != fs::file_type::regular)
        throw InputError(path +
                         ": is not a regular file (a device, FIFO or socket), not a PFM image");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) throw InputError(path + ": cannot open PFM image: " + ec.message());
    return size;
}

} // namespace

ImageF readPfm(const std::string& path) {
    const std::uintmax_t size = pfmFileSize(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open PFM");
    noteInputFile(path, "PFM image"); // no output of this run may replace it
    std::string magic;
    long long w = 0, h = 0;
    double scale = 0;
    in >> magic >> w >> h >> scale;
    in.get();
    if (!in || magic != "PF" || w <= 0 || h <= 0 || w > INT_MAX || h > INT_MAX || scale >= 0)
        throw InputError(path + ": not a little-endian colour PFM");
    // The pixels the header announces must be in the file before any is allocated
    const std::uintmax_t header = std::uintmax_t(in.tellg());
    const std::uintmax_t data = size > header ? size - header : 0;
    const std::uintmax_t rowBytes = std::uintmax_t(w) * 3 * sizeof(float);
    if (data / rowBytes < std::uintmax_t(h))
        throw InputError(path + ": truncated PFM: its header says " + std::to_string(w) + "x" +
                         std::to_string(h) + " pixels, the file holds " + std::to_string(data) +
                         " bytes of pixels");
    ImageF img{int(w), int(h)};
    const size_t row = size_t(w) * 3;
    for (long long y = h - 1; y >= 0; --y)
        in.read(reinterpret_cast<char*>(&img.rgb[size_t(y) * row]),
                std::streamsize(row * sizeof(float)));
    if (!in) throw InputError(path + ": truncated PFM");
    return img;
}

} // namespace rad
