#include "io/VolumeFileReader.h"

#include "io/AcdcInfo.h"
#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/SourceSize.h"
#include "io/TextFields.h"
#include "io/meta/MetaImageReader.h"
#include "io/meta/NrrdReader.h"
#include "io/nifti/NiftiReader.h"
#include "io/output/InputRegistry.h"

namespace phasecast::io {

bool isTrackedSequenceName(const std::filesystem::path& file) {
    const std::string n = lowercase(file.filename().string());
    return endsWith(n, ".igs.mha") || endsWith(n, ".seq.mha") || endsWith(n, ".igs.mhd") || endsWith(n, ".igs.nrrd") ||
           endsWith(n, ".igs.nhdr");
}

std::string volumeFileFormatOf(const std::filesystem::path& file) {
    const std::string n = lowercase(file.filename().string());
    const bool meta = endsWith(n, ".mha") || endsWith(n, ".mhd");
    if (endsWith(n, ".nii") || endsWith(n, ".nii.gz")) return "NIfTI";
    if (isTrackedSequenceName(file)) return meta ? "PLUS sequence (MetaImage)" : "PLUS sequence (NRRD)";
    if (meta) return "MetaImage";
    if (endsWith(n, ".nrrd") || endsWith(n, ".nhdr")) return "NRRD";
    return "";
}

void requireExistingInput(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw InputError(file, "", ec ? "cannot be reached: " + ec.message() : std::string("no such file or directory"));
}

void admitVolumeInput(const std::filesystem::path& file, bool folderFormat) {
    if (!folderFormat) requireRegularFile(file);
    registerInput(file);  // no output of this command may replace it
    if (const auto size = decodedBytesOf(file)) checkMemoryBudget(size->bytes, file, size->field, "its frames decode to");
}

fusion::VolumeSequence readVolumeFile(const std::filesystem::path& file, const Progress& progress) {
    requireExistingInput(file);
    const std::string format = volumeFileFormatOf(file);
    admitVolumeInput(file, false);
    if (format == "NIfTI") {
        fusion::VolumeSequence seq = readNifti(file, progress);
        applyAcdcInfoBeside(file, seq);
        return seq;
    }
    if (format == "MetaImage" || format == "PLUS sequence (MetaImage)") return readMetaImage(file, progress);
    if (format == "NRRD" || format == "PLUS sequence (NRRD)") return readNrrd(file, progress);
    throw InputError(file, "", "unknown file type (expected .nii, .nii.gz, .mha, .mhd, .nrrd or .nhdr)");
}

}  // namespace phasecast::io
