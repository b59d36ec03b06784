// Checks a NIfTI-1 header before any reader allocates: magic, dims, datatype, spacing and the
// data size against the file (for .gz, against the gzip trailer). VTK's reader trusts the
// header; this refuses absurd or inconsistent files with a message naming the field.
#pragma once

#include <cstdint>
#include <filesystem>

namespace phasecast::io {

struct NiftiHeaderSummary {
    int dims[8] = {0};        // dim[0..7]
    double pixdim[8] = {0};
    int datatype = 0;
    int bitpix = 0;
    double voxOffset = 0;
    int xyztUnits = 0;
    bool swapped = false;
    bool compressed = false;
    std::uint64_t dataBytes = 0;  // dims product * bytes per voxel
};

// Throws InputError naming the file and field when the header is malformed or inconsistent.
NiftiHeaderSummary checkNiftiHeader(const std::filesystem::path& file);

}  // namespace phasecast::io
