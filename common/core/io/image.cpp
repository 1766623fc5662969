#include "core/io/image.h"

#include "core/base/error.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace rad {

namespace fs = std::filesystem;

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

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    fs::path target(path);
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(path + ": folder '" + dir.string() + "' does not exist");
    // A hidden name beside the target, unique to this process, so the rename is atomic.
    std::string tmpName = ".";
    tmpName += target.filename().string();
    tmpName += ".tmp";
    tmpName += std::to_string(getpid());
    fs::path tmp = dir / tmpName;
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path + ": cannot write in folder '" + dir.string() + "'");
        out.write(bytes.data(), std::streamsize(bytes.size()));
        out.flush();
        if (!out) {
            out.close();
            fs::remove(tmp, ec);
            throw InputError(path + ": write failed (disk full?)");
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot replace the file: " + ec.message());
    }
}

namespace {
void appendBytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}
} // namespace

void writePng(const std::string& path, const Image8& image) {
    std::string bytes;
    if (!stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 4,
                                image.rgba.data(), image.width * 4))
        throw InputError(path + ": PNG encoding failed");
    writeFileAtomically(path, bytes);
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
void writePfm(const std::string& path, const ImageF& image) {
    std::ostringstream os;
    os << "PF\n" << image.width << ' ' << image.height << "\n-1.0\n";
    std::string bytes = os.str();
    size_t row = size_t(image.width) * 3;
    for (int y = image.height - 1; y >= 0; --y)
        bytes.append(reinterpret_cast<const char*>(&image.rgb[size_t(y) * row]),
                     row * sizeof(float));
    writeFileAtomically(path, bytes);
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
