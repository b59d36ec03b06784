#include "io/video/MovieWriter.h"

#include "io/InputError.h"
#include "io/video/PngWriter.h"
#include "io/TextFields.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phasecast::io {

namespace fs = std::filesystem;

struct MovieWriter::Impl {
    MovieOptions options;
    std::unique_ptr<OutputFile> movie;     // the movie being written (codec found)
    std::unique_ptr<OutputFolder> frames;  // or the folder of PNG frames (no codec)
    cv::VideoWriter video;
    fs::path written;  // where finish() put it
};

namespace {
fs::path pngFolderFor(const fs::path& movie) {
    return movie.parent_path() / (movie.stem().string() + "_frames");
}

// The movie as a player will see it: opened again and its frames counted one by one (the
// container's frame count may be an estimate, and a movie cut short by a full disk or a size
// limit still opens).
void verifyMovie(const fs::path& written, std::size_t expectedFrames, const fs::path& target) {
    cv::VideoCapture capture;
    try {
        capture.open(written.string(), cv::CAP_ANY);
    } catch (const cv::Exception&) {
    }
    if (!capture.isOpened()) throw OutputError(target, "the written movie cannot be opened again (cut short?)");
    std::size_t frames = 0;
    while (frames <= expectedFrames && capture.grab()) ++frames;
    if (frames != expectedFrames)
        throw OutputError(target, "the written movie holds " + std::to_string(frames) + " frame(s), expected " +
                                      std::to_string(expectedFrames) + " (cut short?)");
}
}  // namespace

bool isMovieFileName(const fs::path& file) {
    const std::string ext = lowercase(file.extension().string());
    return ext == ".mp4" || ext == ".avi";
}

const char* movieFileExtensions() { return ".mp4 or .avi"; }

MovieWriter::MovieWriter(const fs::path& file, const MovieOptions& options) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.options = options;
    const std::string ext = lowercase(file.extension().string());
    if (!isMovieFileName(file)) throw InputError(file, "", std::string("expected a movie file ending in ") + movieFileExtensions());
    if (!(options.fps > 0.0 && options.fps <= 240.0)) throw InputError(file, "fps", "expected a frame rate in (0, 240]");
    if (options.size.x < 2 || options.size.y < 2) throw InputError(file, "size", "expected at least 2x2 pixels");

    m.movie = std::make_unique<OutputFile>(file, options.overwrite);  // refuses the target here
    if (!options.forcePngSequence) {
        const int fourcc = ext == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v') : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
        try {
            m.video.open(m.movie->temporary().string(), cv::CAP_ANY, fourcc, options.fps,
                         cv::Size(options.size.x, options.size.y), true);
        } catch (const cv::Exception&) {
        }
    }
    if (!m.video.isOpened()) {
        m.movie.reset();  // removes its temporary file
        m.frames = std::make_unique<OutputFolder>(pngFolderFor(file));
    }
}

MovieWriter::~MovieWriter() {
    // Without finish(): the writer lets go of the file before the output removes it.
    if (impl_) impl_->video.release();
}

bool MovieWriter::isPngSequence() const { return impl_->frames != nullptr; }

void MovieWriter::write(const fusion::RgbaImage& frame) {
    Impl& m = *impl_;
    if (frame.width != m.options.size.x || frame.height != m.options.size.y)
        throw std::invalid_argument("MovieWriter::write: frame size differs from the movie's");
    if (!m.written.empty()) throw std::logic_error("MovieWriter::write after finish()");
    const cv::Mat rgba(frame.height, frame.width, CV_8UC4, const_cast<std::uint8_t*>(frame.pixels.data()));
    if (m.frames) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05zu.png", frames_);
        cv::Mat bgra;
        cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
        m.frames->writeFile(name, encodePng(bgra, m.frames->target() / name));
    } else {
        cv::Mat bgr;
        cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
        m.video.write(bgr);
    }
    ++frames_;
}

fs::path MovieWriter::finish() {
    Impl& m = *impl_;
    if (!m.written.empty()) return m.written;
    if (m.frames) {
        m.frames->commit();
        m.written = m.frames->target();
    } else {
        m.video.release();
        m.movie->commit([&](const fs::path& temporary) { verifyMovie(temporary, frames_, m.movie->target()); });
        m.written = m.movie->target();
    }
    return m.written;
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
