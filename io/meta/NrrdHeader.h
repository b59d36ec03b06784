// The text header of a NRRD file (.nrrd with attached data, .nhdr with a separate data file)
// and what it says about the samples: type, sizes, encoding, which axes are space, which one
// holds colour components and which one is a list of frames (3D Slicer sequences, PLUS
// sequences), the space directions and origin converted to LPS. Parsed by hand because VTK
// 9.1's vtkNrrdReader drops the space directions' orientation and cannot read a list axis.
#pragma once

#include "fusion/Math.h"
#include "io/meta/ImagePayload.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace phasecast::io {

// A rescale beside samples kept in their type (physical = raw * slope + intercept): NRRD has no
// field for it; a phasecast export writes these key/value pairs and the reader applies them.
inline constexpr const char* NrrdRescaleSlopeKey = "phasecast rescale slope";
inline constexpr const char* NrrdRescaleInterceptKey = "phasecast rescale intercept";

struct NrrdHeader {
    std::vector<std::pair<std::string, std::string>> fields;     // "field: value", field lowercased
    std::vector<std::pair<std::string, std::string>> keyValues;  // "key:=value", as written
    std::size_t dataOffset = 0;  // attached data: first byte after the blank line
    bool endsWithBlankLine = false;

    const std::string* field(std::string_view name) const;
    const std::string* keyValue(std::string_view key) const;
};

constexpr std::size_t MaxNrrdHeaderBytes = 64u << 20;

NrrdHeader parseNrrdHeader(std::string_view text, const std::filesystem::path& file);
NrrdHeader readNrrdHeader(const std::filesystem::path& file);

// What the fields mean for reading the samples, axes in file order (axis 0 fastest).
struct NrrdLayout {
    StoredType type = StoredType::UInt8;
    std::vector<std::uint64_t> sizes;
    std::vector<std::string> kinds;           // lowercased, "" when absent
    std::vector<int> spatialAxes;             // 2 or 3 axes, in index order
    std::vector<dvec3> axisSteps;             // per spatial axis: LPS mm per index step
    dvec3 origin{0.0};                        // LPS, centre of the first sample
    int componentAxis = -1;                   // colour/vector axis, or -1
    int frameAxis = -1;                       // list/time axis, or -1
    Compression compression = Compression::None;
    bool bigEndian = false;
    std::filesystem::path dataFile;           // empty: attached after the header
    long long byteSkip = 0;                   // -1: data at the end of the file
    std::uint64_t dataBytes = 0;              // sizes product * sample size, checked
};

// Throws InputError naming the NRRD field that is missing, malformed or unsupported.
NrrdLayout decodeNrrdHeader(const NrrdHeader& header, const std::filesystem::path& file);

}  // namespace phasecast::io
