// Small files for the scene tests: tiny NIfTI sequences written into a scratch folder, and
// scene JSON text written by hand.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/nifti/NiftiWriter.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace phasecast::test {

// A uint8 sequence of `frames` frames on a dims grid whose voxel values are (x + y + z + f) * 3.
inline fusion::VolumeSequence tinySequence(ivec3 dims, int frames, dvec3 spacing = dvec3(1.5)) {
    fusion::VolumeSequence seq;
    seq.geometry.dims = dims;
    seq.geometry.spacing = spacing;
    seq.geometry.origin = dvec3(-10.0, 4.0, 2.5);
    seq.scalarType = fusion::ScalarType::UInt8;
    for (int f = 0; f < frames; ++f) {
        auto data = std::make_shared<std::vector<std::byte>>(seq.geometry.voxelCount());
        std::size_t i = 0;
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) (*data)[i++] = std::byte((x + y + z + f) * 3 % 256);
        seq.frames.push_back(data);
    }
    seq.setEvenPhases();
    return seq;
}

inline std::filesystem::path writeTinyVolume(const std::filesystem::path& file, ivec3 dims, int frames) {
    std::filesystem::create_directories(file.parent_path());
    io::writeNifti(tinySequence(dims, frames), file);
    return file;
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

}  // namespace phasecast::test
