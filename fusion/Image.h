// An 8-bit RGBA picture, rows top to bottom: what a render produces and a screenshot writes.
#pragma once

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4, row 0 at the top

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0) {}
    std::uint8_t* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 4; }
    const std::uint8_t* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * 4; }
};

}  // namespace phasecast::fusion
