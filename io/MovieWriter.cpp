#include "io/MovieWriter.h"

#include "io/InputError.h"
#include "io/PngWriter.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace phasecast::io {

namespace fs = std::filesystem;

struct MovieWriter::Impl {
    fs::path target;      // the movie file (or the PNG folder once it fell back)
    fs::path temporary;   // what is being written: a file, or a folder of PNGs
    MovieOptions options;
    cv::VideoWriter video;
    bool pngSequence = false;
    bool finished = false;
};

namespace {
std::string lowerExtension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

fs::path temporaryBeside(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // The extension stays last: OpenCV picks the container by it.
    return dir / (".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "." + target.filename().string());
}

fs::path pngFolderFor(const fs::path& movie) {
    return movie.parent_path() / (movie.stem().string() + "_frames");
}
}  // namespace

MovieWriter::MovieWriter(const fs::path& file, const MovieOptions& options) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.options = options;
    const std::string ext = lowerExtension(file);
    if (ext != ".mp4" && ext != ".avi") throw InputError(file, "", "expected a movie file ending in .mp4 or .avi");
    if (!(options.fps > 0.0 && options.fps <= 240.0)) throw InputError(file, "fps", "expected a frame rate in (0, 240]");
    if (options.size.x < 2 || options.size.y < 2) throw InputError(file, "size", "expected at least 2x2 pixels");
    std::error_code ec;
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    if (!fs::is_directory(dir, ec)) throw InputError(file, "", "the folder " + dir.string() + " does not exist");
    if (options.overwrite == Overwrite::No && fs::exists(file, ec))
        throw InputError(file, "", "exists already; not overwriting it (pass --overwrite to replace it)");

    m.target = file;
    m.temporary = temporaryBeside(file);
    if (!options.forcePngSequence) {
        const int fourcc = ext == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v') : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
        try {
            m.video.open(m.temporary.string(), cv::CAP_ANY, fourcc, options.fps, cv::Size(options.size.x, options.size.y), true);
        } catch (const cv::Exception&) {
        }
    }
    if (!m.video.isOpened()) {
        fs::remove(m.temporary, ec);
        m.pngSequence = true;
        m.target = pngFolderFor(file);
        if (options.overwrite == Overwrite::No && fs::exists(m.target, ec))
            throw InputError(m.target, "", "exists already; not overwriting it (pass --overwrite to replace it)");
        m.temporary = temporaryBeside(m.target);
        fs::create_directory(m.temporary, ec);
        if (ec) throw InputError(m.target, "", "no movie codec opened and the PNG folder cannot be made: " + ec.message());
    }
}

MovieWriter::~MovieWriter() {
    if (impl_ && !impl_->finished) {
        impl_->video.release();
        std::error_code ec;
        fs::remove_all(impl_->temporary, ec);
    }
}

bool MovieWriter::isPngSequence() const { return impl_->pngSequence; }

void MovieWriter::write(const fusion::RgbaImage& frame) {
    Impl& m = *impl_;
    if (frame.width != m.options.size.x || frame.height != m.options.size.y)
        throw std::invalid_argument("MovieWriter::write: frame size differs from the movie's");
    if (m.pngSequence) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05zu.png", frames_);
        writePng(frame, m.temporary / name, Overwrite::Yes);
    } else {
        const cv::Mat rgba(frame.height, frame.width, CV_8UC4, const_cast<std::uint8_t*>(frame.pixels.data()));
        cv::Mat bgr;
        cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
        m.video.write(bgr);
    }
    ++frames_;
}

fs::path MovieWriter::finish() {
    Impl& m = *impl_;
    if (m.finished) return m.target;
    m.video.release();
    std::error_code ec;
    if (m.options.overwrite == Overwrite::Yes) fs::remove_all(m.target, ec);
    else if (fs::exists(m.target, ec)) throw InputError(m.target, "", "appeared while the movie was written; not overwriting it");
    fs::rename(m.temporary, m.target, ec);
    if (ec) throw InputError(m.target, "", "cannot move the written movie into place: " + ec.message());
    m.finished = true;
    return m.target;
}

std::size_t movieFrameCount(double cycles, double fps, double bpm, double speed) {
    const double n = cycles * fps * 60.0 / (bpm * speed);
    return std::max<std::size_t>(1, std::size_t(std::llround(n)));
}

double movieFramePhase(std::size_t frame, double fps, double bpm, double speed) {
    const double x = double(frame) * bpm * speed / (60.0 * fps);
    return x - std::floor(x);
}

}  // namespace phasecast::io
