// Picture comparisons for GL tests: PSNR and max difference over RGB, and, on failure, the
// actual, expected and difference pictures written as PPM files next to the test's scratch
// folder so that a failing run shows what went wrong.
#pragma once

#include "fusion/Image.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace phasecast::test {

// The most a GPU picture's pixel may differ from the CPU reference's (grey levels, any channel),
// beside the PSNR a reference check asks for. It catches what an average hides: a few pixels
// badly wrong (a plane missing from its depth, a hole, a wrong colour map) still pass 40 dB on a
// large picture. 24: the render tier's pictures differ by 1 on llvmpipe, by 3 where a shaded
// sample falls on either side of a voxel edge and by 8 where max-opacity picks the other volume
// at a tie; a GPU's float rounding takes some of the rest.
inline constexpr int MaxReferenceDifference = 24;

struct ImageDifference {
    double psnr = std::numeric_limits<double>::infinity();
    int maxDifference = 0;
    double meanDifference = 0.0;
};

inline ImageDifference compareImages(const fusion::RgbaImage& a, const fusion::RgbaImage& b) {
    ImageDifference d;
    if (a.width != b.width || a.height != b.height) {
        d.psnr = 0.0;
        d.maxDifference = 255;
        return d;
    }
    double se = 0.0, sum = 0.0;
    const std::size_t n = std::size_t(a.width) * a.height;
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.pixels[i * 4 + c]) - int(b.pixels[i * 4 + c]));
            se += double(diff) * diff;
            sum += diff;
            d.maxDifference = std::max(d.maxDifference, diff);
        }
    const double mse = se / double(n * 3);
    d.meanDifference = sum / double(n * 3);
    d.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return d;
}

inline void writePpm(const fusion::RgbaImage& image, const std::filesystem::path& file) {
    std::ofstream out(file, std::ios::binary);
    out << "P6\n" << image.width << " " << image.height << "\n255\n";
    for (std::size_t i = 0; i < std::size_t(image.width) * image.height; ++i)
        out.write(reinterpret_cast<const char*>(&image.pixels[i * 4]), 3);
}

// Writes actual/expected/diff (diff amplified 8x) under the temp folder; returns the folder.
inline std::filesystem::path writeFailureImages(const std::string& name, const fusion::RgbaImage& actual,
                                                const fusion::RgbaImage& expected) {
    const auto dir = std::filesystem::temp_directory_path() / "phasecast-test-failures";
    std::filesystem::create_directories(dir);
    writePpm(actual, dir / (name + "-actual.ppm"));
    writePpm(expected, dir / (name + "-expected.ppm"));
    if (actual.width == expected.width && actual.height == expected.height) {
        fusion::RgbaImage diff(actual.width, actual.height);
        for (std::size_t i = 0; i < diff.pixels.size(); ++i)
            diff.pixels[i] = std::uint8_t(std::min(255, 8 * std::abs(int(actual.pixels[i]) - int(expected.pixels[i]))));
        writePpm(diff, dir / (name + "-diff.ppm"));
    }
    return dir;
}

// The fraction of pixels that are not the background colour (a picture that shows something).
inline double coveredFraction(const fusion::RgbaImage& image, int threshold = 8) {
    std::size_t covered = 0;
    const std::size_t n = std::size_t(image.width) * image.height;
    for (std::size_t i = 0; i < n; ++i)
        if (image.pixels[i * 4] + image.pixels[i * 4 + 1] + image.pixels[i * 4 + 2] > threshold) ++covered;
    return double(covered) / double(n);
}

}  // namespace phasecast::test
