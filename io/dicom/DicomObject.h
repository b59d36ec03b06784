// One DICOM file read whole: its header fields and its decoded frames. Pixels come out as
// phasecast stores them: palette colour and YBR turned into interleaved 8-bit RGB, bits beyond
// Bits Stored masked (and sign-extended for signed data), 32/64-bit data as float32.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/dicom/DicomHeader.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

struct DicomObject {
    DicomHeader header;
    fusion::ScalarType scalarType = fusion::ScalarType::UInt8;
    int components = 1;  // 1, or 3 for RGB
    int columns = 0, rows = 0;
    std::vector<fusion::FrameData> frames;  // columns * rows * components scalars each

    std::size_t bytesPerFrame() const {
        return std::size_t(columns) * std::size_t(rows) * std::size_t(components) * fusion::bytesPerScalar(scalarType);
    }
};

// Reads and decodes a DICOM file. Throws InputError naming the file and the tag: no pixel
// data, a truncated or undecodable pixel stream, an unsupported pixel format, or a size beyond
// io::MaxImageBytes (checked before anything that large is allocated).
DicomObject readDicomObject(const std::filesystem::path& file);

}  // namespace phasecast::io
