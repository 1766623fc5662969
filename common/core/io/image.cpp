#include "core/io/image.h"

#include "core/base/error.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstring>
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

ImageF readPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open PFM");
    std::string magic;
    int w = 0, h = 0;
    double scale = 0;
    in >> magic >> w >> h >> scale;
    in.get();
    if (magic != "PF" || w <= 0 || h <= 0 || scale >= 0)
        throw InputError(path + ": not a little-endian colour PFM");
    ImageF img(w, h);
    size_t row = size_t(w) * 3;
    for (int y = h - 1; y >= 0; --y)
        in.read(reinterpret_cast<char*>(&img.rgb[size_t(y) * row]),
                std::streamsize(row * sizeof(float)));
    if (!in) throw InputError(path + ": truncated PFM");
    return img;
}

} // namespace rad
