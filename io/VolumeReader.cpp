#include "io/VolumeReader.h"

#include "io/AcdcInfo.h"
#include "io/InputError.h"
#include "io/TextFields.h"
#include "io/VolumeFileReader.h"
#include "io/nifti/NiftiReader.h"
#include "io/video/CineFormats.h"
#include "io/vtk/VtiReader.h"

namespace phasecast::io {

std::string volumeFormatOf(const std::filesystem::path& file) {
    if (std::string format = volumeFileFormatOf(file); !format.empty()) return format;
    if (endsWith(lowercase(file.filename().string()), ".vti")) return "VTK image";
    return cineFormatOf(file);  // DICOM, video, folders
}

fusion::VolumeSequence readVolumeSequence(const std::filesystem::path& file, const Progress& progress) {
    requireExistingInput(file);
    if (!volumeFileFormatOf(file).empty()) return readVolumeFile(file, progress);  // the lean formats
    const std::string format = volumeFormatOf(file);
    // Folders only where a format is a folder (DICOM series, numbered pictures).
    std::error_code ec;
    admitVolumeInput(file, std::filesystem::is_directory(file, ec) && format == cineFormatOf(file));
    if (format == "VTK image") return readVti(file, progress);
    if (!format.empty()) return readCineFormat(file, format, progress);
    throw InputError(file, "", "unknown file type (expected .nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr or .vti)");
}


void readVolumeFrameByFrame(const std::filesystem::path& file, const FrameByFrame& to, const Progress& progress) {
    if (volumeFormatOf(file) == "NIfTI") {
        requireExistingInput(file);
        admitVolumeInput(file, false);
        NiftiFrameByFrame nifti;
        nifti.prepare = [&](fusion::VolumeSequence& header) { applyAcdcInfoBeside(file, header); };
        nifti.onHeader = to.onHeader;
        nifti.onFrame = to.onFrame;
        nifti.buffers = to.buffers;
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
