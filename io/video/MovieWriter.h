// Movies of a rendered sequence: MP4 (MPEG-4 part 2, "mp4v") or AVI (Motion JPEG) through
// OpenCV's videoio; where no codec opens, a numbered PNG sequence in a folder instead
// (FILE without its extension + "_frames/frame_00000.png"). Both go through the output module
// (io/output/OutputFile.h): written under a temporary name beside the target, opened again and
// their frames counted, then renamed into place by finish(); a cancelled, failed or interrupted
// export leaves nothing behind. An existing movie file is replaced only when asked; an existing
// frames folder, never.
#pragma once

#include "fusion/Image.h"
#include "fusion/Math.h"
#include "io/output/OutputFile.h"

#include <filesystem>
#include <memory>

namespace phasecast::io {

// Whether the file name is one of a movie MovieWriter writes, and those endings as text
// (".mp4 or .avi"), for the messages of the commands that take a movie name.
bool isMovieFileName(const std::filesystem::path& file);
const char* movieFileExtensions();

struct MovieOptions {
    double fps = 25.0;
    ivec2 size{512, 512};
    Overwrite overwrite = Overwrite::No;
    bool forcePngSequence = false;  // skip the codecs (tests of the fallback)
};

class MovieWriter {
public:
    // Throws InputError for a bad request (extension, fps, size); OutputError when the target is
    // refused (it exists and overwrite is No, it is not a regular file, its folder is missing)
    // or not even the PNG fallback can be written.
    MovieWriter(const std::filesystem::path& file, const MovieOptions& options);
    ~MovieWriter();  // without finish(): removes what was written
    MovieWriter(const MovieWriter&) = delete;
    MovieWriter& operator=(const MovieWriter&) = delete;

    // Appends one frame; its size must be options.size.
    void write(const fusion::RgbaImage& frame);
    // Closes the movie, opens it again to count its frames, moves it into place; returns where
    // it went (the file, or the PNG folder when the codecs were unavailable). OutputError when
    // the movie is not whole.
    std::filesystem::path finish();

    bool isPngSequence() const;
    std::size_t framesWritten() const { return frames_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::size_t frames_ = 0;
};

// Frames of a movie of `cycles` heart beats at `fps` for a heart rate (beats per minute) at
// playback `speed`: round(cycles * fps * 60 / (bpm * speed)), at least 1. Frame i shows phase
// fract(i * bpm * speed / (60 * fps)).
std::size_t movieFrameCount(double cycles, double fps, double bpm, double speed = 1.0);
double movieFramePhase(std::size_t frame, double fps, double bpm, double speed = 1.0);

}  // namespace phasecast::io
