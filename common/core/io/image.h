// Images: 8-bit RGBA for PNG, linear float RGB for PFM (HDR: radiance B/pi, per docs/DESIGN.md §4).
// Rows run top to bottom in memory. Writes go through an OutputSet (core/io/output_set.h): a
// temporary file renamed at the end, so a failure never leaves a half-written image.
#pragma once

#include "core/io/output_set.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rad {

struct Image8 {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // width*height*4, top row first

    Image8() = default;
    Image8(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}
    std::uint8_t* at(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const std::uint8_t* at(int x, int y) const {
        return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
    }
    void flipRows(); // GL reads bottom row first
};

struct ImageF {
    int width = 0, height = 0;
    std::vector<float> rgb; // width*height*3, linear, top row first

    ImageF() = default;
    ImageF(int w, int h) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, 0.f) {}
    float* at(int x, int y) { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
    const float* at(int x, int y) const {
        return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
    }
};

// The bytes of the files, for an OutputSet.
std::string pngBytes(const Image8& image);
std::string pfmBytes(const ImageF& image);

// Each throws InputError naming the path on failure.
void writePng(const std::string& path, const Image8& image);
Image8 readPng(const std::string& path);
void writePfm(const std::string& path, const ImageF& image);
ImageF readPfm(const std::string& path);

} // namespace rad
