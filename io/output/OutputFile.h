// The one way phasecast writes a file. An output is written to a temporary file in the target's
// folder; every write and the close are checked; the file and then the folder are fsynced; only
// then is it renamed into place. A failure or a signal removes the temporary file and leaves the
// final path as it was (TemporaryFiles.h). Errors are OutputError (exit code 5) with the path and
// the operating system's reason.
//
// Targets: a path that exists (whatever it is: a file, a folder, a link, a dangling link) is
// refused unless Overwrite::Yes; with it, only a regular file is replaced, atomically (rename
// over it): a folder is never removed and a link never followed. A target that is one of the
// command's inputs (InputRegistry.h) is refused, overwrite or not.
#pragma once

#include "io/output/OutputError.h"
#include "io/output/TemporaryFiles.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string_view>

namespace phasecast::io {

enum class Overwrite { No, Yes };

// Throws OutputError when `target` may not be written (the rules above; its folder must exist
// and be a folder). Commands call it for every output before the long work starts; the writers
// call it again before the rename.
void checkOutputTarget(const std::filesystem::path& target, Overwrite overwrite);

// Creates an output folder and its parents; OutputError with the OS reason when it cannot, or
// when the path exists and is not a folder.
void makeOutputFolder(const std::filesystem::path& folder);

// The target's folder ("." for a bare name).
std::filesystem::path outputFolderOf(const std::filesystem::path& target);

class OutputFile {
public:
    // Checks the target and creates the temporary file (exclusively, mode 0666 less umask).
    OutputFile(const std::filesystem::path& target, Overwrite overwrite);
    ~OutputFile();  // without commit(): removes the temporary file
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void write(const void* data, std::size_t bytes);
    void write(std::string_view text) { write(text.data(), text.size()); }

    // For a library that writes by file name (VTK, OpenCV videoio): the temporary file's name.
    // It ends with the target's whole file name, so that libraries choosing the format by the
    // extension choose the target's. The library may truncate and rewrite it; commit() then
    // syncs what the library left there.
    const std::filesystem::path& temporary() const { return temporary_; }
    const std::filesystem::path& target() const { return target_; }

    // Syncs and closes the file, runs `verify` on the finished temporary file (it throws to
    // refuse it, e.g. a movie with frames missing), checks the target again, renames the file
    // into place and syncs the folder.
    void commit(const std::function<void(const std::filesystem::path& temporary)>& verify = {});

private:
    void discard() noexcept;

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    Overwrite overwrite_;
    int fd_ = -1;
    bool committed_ = false;
    TemporaryRegistration registration_;
};

// A whole output at once: text, JSON, an encoded picture.
void writeOutputFile(const std::filesystem::path& target, Overwrite overwrite, std::string_view bytes);

// A library writes the temporary file by name (`write(temporary)`), then it is checked
// (`verify`), synced and renamed as any output. The library's own errors are its to throw.
void writeOutputWithLibrary(const std::filesystem::path& target, Overwrite overwrite,
                            const std::function<void(const std::filesystem::path& temporary)>& write,
                            const std::function<void(const std::filesystem::path& temporary)>& verify = {});

// A folder output made of files (the PNG frames of a movie without a codec): written into a
// temporary folder beside the target, each file checked and synced, then renamed into place.
// A folder target is never replaced: an existing one is refused even with Overwrite::Yes.
class OutputFolder {
public:
    explicit OutputFolder(const std::filesystem::path& target);
    ~OutputFolder();  // without commit(): removes the temporary folder
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    // Writes `name` (a plain file name) inside the temporary folder.
    void writeFile(const std::string& name, std::string_view bytes);
    std::size_t fileCount() const { return files_; }
    const std::filesystem::path& target() const { return target_; }
    // Checks that every file written is there with its size, syncs, renames into place.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    std::size_t files_ = 0;
    std::uintmax_t bytes_ = 0;
    bool committed_ = false;
    TemporaryRegistration registration_;
};

}  // namespace phasecast::io
