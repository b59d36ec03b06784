#include "io/dicom/FanSearchBox.h"

#include "io/InputError.h"
#include "io/dicom/DicomReader.h"
#include "io/dicom/DicomUltrasoundRegions.h"

namespace phasecast::io {

fusion::PixelBox fanSearchBox(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec) || !isDicomFile(file)) return {};
    try {
        const UltrasoundCineFields fields = readUltrasoundCineFields(file);
        if (const auto r = imageRegion(fields.regions)) return r->bounds;
    } catch (const InputError&) {
        // Malformed region fields: the whole image (the cine reader says what is wrong).
    }
    return {};
}

}  // namespace phasecast::io
