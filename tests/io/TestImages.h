// Test images of known geometry and writers for the formats the readers take, so that a test
// can write one grid through every format and check where a chosen voxel lands in the world.
// The writers are deliberately independent of the readers (written from the format specs).
#pragma once

#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <string>

namespace phasecast::test {

// A small int16 grid whose voxel (i,j,k) of frame f holds i + 10 j + 100 k + 1000 f, so that any
// voxel can be found again after a round trip.
fusion::VolumeSequence markedGrid(const ivec3& dims, const dvec3& spacing, const dvec3& origin, const dmat3& direction,
                                  int frames = 1);
// Rotation by angles (radians) about x, then y, then z.
dmat3 rotation(double ax, double ay, double az);

struct MetaOptions {
    bool compressed = false;
    bool separateRaw = false;  // .mhd + .raw
    bool bigEndian = false;
    std::string extraHeader;   // lines added before ElementDataFile
};
void writeTestMetaImage(const fusion::VolumeSequence& s, const std::filesystem::path& file, const MetaOptions& o = {});

struct NrrdOptions {
    std::string space = "left-posterior-superior";  // or right-anterior-superior
    bool gzip = false;
    bool detached = false;  // .nhdr + .raw(.gz)
    bool bigEndian = false;
};
void writeTestNrrd(const fusion::VolumeSequence& s, const std::filesystem::path& file, const NrrdOptions& o = {});

// ASCII VTK XML image data with a Direction matrix (one frame).
void writeTestVti(const fusion::VolumeSequence& s, const std::filesystem::path& file);

// zlib (or gzip with `gzip`) compression of a buffer.
std::string deflateBytes(const std::string& data, bool gzip);
std::string readBytes(const std::filesystem::path& file);
void writeBytes(const std::filesystem::path& file, const std::string& data);

// World position of the voxel holding `marker` in frame `frame`; fails the test if absent.
dvec3 worldOfMarker(const fusion::VolumeSequence& s, int marker, std::size_t frame = 0);

}  // namespace phasecast::test
