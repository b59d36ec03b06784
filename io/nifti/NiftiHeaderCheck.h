// Reads and checks a NIfTI-1 (348-byte) or NIfTI-2 (540-byte) header before any voxel memory is
// committed: magic, dims, datatype, spacing, the data size against the file (for .gz, against the
// gzip trailer when the file is one gzip member), and the fields that place the grid (qform,
// sform). Both versions come out as one summary, so that the geometry rules are the same for both.
#pragma once

#include <cstdint>
#include <filesystem>

namespace phasecast::io {

struct NiftiHeaderSummary {
    int version = 1;              // 1 or 2
    std::int64_t dims[8] = {0};   // dim[0..7]
    double pixdim[8] = {0};       // pixdim[0] is qfac (-1 or 1; 0 is read as 1)
    int datatype = 0;
    int bitpix = 0;
    std::uint64_t voxOffset = 0;
    int xyztUnits = 0;
    double sclSlope = 0, sclInter = 0;
    int qformCode = 0, sformCode = 0;
    double quatern[3] = {0};      // b, c, d
    double qoffset[3] = {0};
    double srow[3][4] = {{0}};
    bool swapped = false;
    bool compressed = false;
    std::uint64_t dataBytes = 0;  // dims product * bytes per voxel
};

// Throws InputError naming the file and field when the header is malformed or inconsistent.
NiftiHeaderSummary checkNiftiHeader(const std::filesystem::path& file);

}  // namespace phasecast::io
