// Recognizes DICOM files, folders and DICOMDIRs and sends each to its reader.
#include "io/dicom/DicomReader.h"

#include "io/InputError.h"

#include <algorithm>
#include <fstream>

namespace phasecast::io {

bool isDicomFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return false;
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".dcm" || ext == ".dicom") return true;
    std::ifstream in(file, std::ios::binary);
    char head[132] = {};
    if (!in.read(head, sizeof head)) return false;
    return std::equal(head + 128, head + 132, "DICM");
}

bool isDicomDirName(const std::filesystem::path& file) {
    std::string name = file.filename().string();
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return name == "DICOMDIR";
}

bool isDicomFolder(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return false;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
        if (isDicomFile(entry.path())) return true;
    return false;
}

fusion::VolumeSequence readDicom(const std::filesystem::path& fileOrFolder, const Progress& progress) {
    std::error_code ec;
    if (std::filesystem::is_directory(fileOrFolder, ec)) return readDicomSeries(fileOrFolder, progress);
    if (!std::filesystem::is_regular_file(fileOrFolder, ec)) throw InputError(fileOrFolder, "", "no such file or folder");
    if (isDicomDirName(fileOrFolder)) return readDicomDir(fileOrFolder, progress);
    return readDicomFile(fileOrFolder, progress);
}

}  // namespace phasecast::io
