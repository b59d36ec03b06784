#include "io/VolumeReader.h"

#include "io/AcdcInfo.h"
#include "io/InputError.h"
#include "io/NiftiReader.h"

#include <algorithm>

namespace phasecast::io {

namespace {
std::string lowerName(const std::filesystem::path& file) {
    std::string n = file.filename().string();
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return n;
}
bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::string volumeFormatOf(const std::filesystem::path& file) {
    const std::string n = lowerName(file);
    if (endsWith(n, ".nii") || endsWith(n, ".nii.gz")) return "NIfTI";
    return "";
}

fusion::VolumeSequence readVolumeSequence(const std::filesystem::path& file, const Progress& progress) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw InputError(file, "", "no such file or directory");
    const std::string format = volumeFormatOf(file);
    fusion::VolumeSequence seq;
    if (format == "NIfTI") {
        seq = readNifti(file, progress);
        applyAcdcInfoBeside(file, seq);
    } else {
        throw InputError(file, "", "unknown file type (expected .nii or .nii.gz)");
    }
    return seq;
}

}  // namespace phasecast::io
