#include "io/video/ImageFolderReader.h"

#include "io/InputError.h"
#include "io/NaturalOrder.h"
#include "io/video/PlanarCineBuilder.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>

namespace phasecast::io {

namespace {
// JPEG rounds chroma: gray pictures decode with R, G, B a few levels apart.
constexpr int kJpegGrayTolerance = 6;

std::string lowerExtension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}
bool isJpeg(const std::filesystem::path& file) {
    const std::string ext = lowerExtension(file);
    return ext == ".jpg" || ext == ".jpeg";
}
}  // namespace

bool isImageFile(const std::filesystem::path& file) {
    const std::string ext = lowerExtension(file);
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff";
}

std::vector<std::filesystem::path> imageFilesIn(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (entry.is_regular_file(ec) && isImageFile(entry.path())) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
        return naturalLess(a.filename().string(), b.filename().string());
    });
    return files;
}

bool isImageFolder(const std::filesystem::path& dir) {
    std::error_code ec;
    return std::filesystem::is_directory(dir, ec) && !imageFilesIn(dir).empty();
}

fusion::VolumeSequence readImageFolder(const std::filesystem::path& dir, const Progress& progress) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir, "", "no such folder");
    const std::vector<std::filesystem::path> files = imageFilesIn(dir);
    if (files.empty()) throw InputError(dir, "", "no pictures in this folder (expected .png, .jpg, .bmp or .tif files)");
    const bool lossy = std::any_of(files.begin(), files.end(), isJpeg);

    PlanarCineBuilder builder(dir, lossy ? kJpegGrayTolerance : 0);
    for (std::size_t i = 0; i < files.size(); ++i) {
        cv::Mat picture;
        try {
            // OpenCV refuses pictures beyond 2^30 pixels before allocating (CV_IO_MAX_IMAGE_PIXELS).
            picture = cv::imread(files[i].string(), cv::IMREAD_UNCHANGED);
        } catch (const cv::Exception& e) {
            throw InputError(files[i], "", std::string("could not be decoded: ") + e.what());
        }
        if (picture.empty()) throw InputError(files[i], "", "could not be decoded as a picture");
        if (picture.depth() == CV_16U && picture.channels() > 1) picture.convertTo(picture, CV_8U, 1.0 / 257.0);
        if (i == 0) {
            // Refuse an absurd folder from its first picture, before decoding the rest.
            const std::uint64_t frameBytes = std::uint64_t(picture.total()) * (picture.depth() == CV_16U ? 2 : 3);
            if (frameBytes * files.size() > MaxImageBytes)
                throw InputError(dir, "", std::to_string(files.size()) + " pictures of " + std::to_string(picture.cols) + " x " +
                                              std::to_string(picture.rows) + " would exceed the memory limit");
        }
        builder.add(picture, files[i]);
        if (progress) progress(double(i + 1) / double(files.size()), "reading pictures");
    }
    return builder.finish(0.0);
}

}  // namespace phasecast::io
