#include "io/VolumeReader.h"

#include "io/AcdcInfo.h"
#include "io/video/CineFormats.h"
#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/meta/MetaImageReader.h"
#include "io/nifti/NiftiReader.h"
#include "io/meta/NrrdReader.h"
#include "io/SourceSize.h"
#include "io/TextFields.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/vtk/VtiReader.h"
#include "io/output/InputRegistry.h"

namespace phasecast::io {

std::string volumeFormatOf(const std::filesystem::path& file) {
    const std::string n = lowercase(file.filename().string());
    if (endsWith(n, ".nii") || endsWith(n, ".nii.gz")) return "NIfTI";
    if (isTrackedSequenceName(file)) return endsWith(n, ".mha") || endsWith(n, ".mhd") ? "PLUS sequence (MetaImage)" : "PLUS sequence (NRRD)";
    if (endsWith(n, ".mha") || endsWith(n, ".mhd")) return "MetaImage";
    if (endsWith(n, ".nrrd") || endsWith(n, ".nhdr")) return "NRRD";
    if (endsWith(n, ".vti")) return "VTK image";
    if (std::string cine = cineFormatOf(file); !cine.empty()) return cine;  // DICOM, video, folders
    return "";
}

namespace {
// The checks every read makes before a voxel is read: it exists, is a regular file (or a folder
// where the format is one), is registered as an input, and fits the host memory budget.
std::string checkBeforeReading(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw InputError(file, "", ec ? "cannot be reached: " + ec.message() : std::string("no such file or directory"));
    const std::string format = volumeFormatOf(file);
    // Folders only where a format is a folder (DICOM series, numbered pictures); anything else
    // must be a regular file, never a FIFO or a device (reading one would wait or never end).
    if (!std::filesystem::is_directory(file, ec) || format != cineFormatOf(file)) requireRegularFile(file);
    registerInput(file);  // no output of this command may replace it
    if (const auto size = decodedBytesOf(file)) checkMemoryBudget(size->bytes, file, size->field, "its frames decode to");
    return format;
}
}  // namespace

fusion::VolumeSequence readVolumeSequence(const std::filesystem::path& file, const Progress& progress) {
    const std::string format = checkBeforeReading(file);
    fusion::VolumeSequence seq;
    if (format == "NIfTI") {
        seq = readNifti(file, progress);
        applyAcdcInfoBeside(file, seq);
    } else if (format == "MetaImage" || format == "PLUS sequence (MetaImage)") {
        seq = readMetaImage(file, progress);
    } else if (format == "NRRD" || format == "PLUS sequence (NRRD)") {
        seq = readNrrd(file, progress);
    } else if (format == "VTK image") {
        seq = readVti(file, progress);
    } else if (!cineFormatOf(file).empty()) {
        seq = readCineFormat(file, format, progress);
    } else {
        throw InputError(file, "", "unknown file type (expected .nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr or .vti)");
    }
    return seq;
}

}  // namespace phasecast::io

namespace phasecast::io {

void readVolumeFrameByFrame(const std::filesystem::path& file, const FrameByFrame& to, const Progress& progress) {
    if (volumeFormatOf(file) == "NIfTI") {
        checkBeforeReading(file);
        NiftiFrameByFrame nifti;
        nifti.prepare = [&](fusion::VolumeSequence& header) { applyAcdcInfoBeside(file, header); };
        nifti.onHeader = to.onHeader;
        nifti.onFrame = to.onFrame;
        readNiftiFrameByFrame(file, nifti, progress);
        return;
    }
    fusion::VolumeSequence whole = readVolumeSequence(file, progress);
    std::vector<fusion::FrameData> frames(whole.frames.size());
    std::swap(frames, whole.frames);
    whole.frames.resize(frames.size());
    if (to.onHeader) to.onHeader(whole);
    for (std::size_t k = 0; k < frames.size(); ++k) to.onFrame(k, std::move(frames[k]));
}

}  // namespace phasecast::io
