#include "io/video/CineFormats.h"

#include "io/dicom/DicomReader.h"
#include "io/video/ImageFolderReader.h"
#include "io/InputError.h"
#include "io/video/VideoReader.h"

namespace phasecast::io {

std::string cineFormatOf(const std::filesystem::path& fileOrFolder) {
    std::error_code ec;
    if (std::filesystem::is_directory(fileOrFolder, ec)) {
        // DICOM wins: exports often put a thumbnail or a report picture beside the slices.
        if (isDicomFolder(fileOrFolder)) return "DICOM series";
        if (isImageFolder(fileOrFolder)) return "image folder";
        return "";
    }
    if (isVideoFile(fileOrFolder)) return "video";
    if (isDicomDirName(fileOrFolder) && isDicomFile(fileOrFolder)) return "DICOMDIR";
    if (isDicomFile(fileOrFolder)) return "DICOM";
    return "";
}

fusion::VolumeSequence readCineFormat(const std::filesystem::path& fileOrFolder, const std::string& format,
                                      const Progress& progress) {
    if (format == "DICOM") return readDicomFile(fileOrFolder, progress);
    if (format == "DICOMDIR") return readDicomDir(fileOrFolder, progress);
    if (format == "DICOM series") return readDicomSeries(fileOrFolder, progress);
    if (format == "video") return readVideo(fileOrFolder, progress);
    if (format == "image folder") return readImageFolder(fileOrFolder, progress);
    throw InputError(fileOrFolder, "", "not a DICOM file, DICOM folder, video or picture folder");
}

}  // namespace phasecast::io
