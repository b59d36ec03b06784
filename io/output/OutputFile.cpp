#include "io/output/OutputFile.h"

#include "io/output/InputRegistry.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phasecast::io {

namespace fs = std::filesystem;

OutputError systemOutputError(const fs::path& file, const std::string& what, int errorNumber) {
    return OutputError(file, what + ": " + std::error_code(errorNumber, std::generic_category()).message());
}

namespace {

const char* kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISLNK(mode)) return "a symbolic link";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// Beside the target, hidden, unique per process and call; the target's whole name stays last.
fs::path temporaryBeside(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    return outputFolderOf(target) /
           (".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "." + target.filename().string());
}

void syncFolder(const fs::path& folder, const fs::path& blame) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        throw systemOutputError(blame, "cannot open its folder to sync it", e);
    }
    const int r = ::fsync(fd);
    const int e = errno;
    ::close(fd);
    // Some file systems cannot sync a folder (EINVAL); the rename itself has happened.
    if (r != 0 && e != EINVAL && e != EROFS) throw systemOutputError(blame, "cannot sync its folder", e);
}

void syncByName(const fs::path& file, const fs::path& blame) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        throw systemOutputError(blame, "cannot open the written file to sync it", e);
    }
    const int r = ::fsync(fd);
    const int e = errno;
    ::close(fd);
    if (r != 0) throw systemOutputError(blame, "cannot sync the written file", e);
}

// Renames without ever replacing what is there (renameat2 RENAME_NOREPLACE; link + unlink where
// the file system lacks it). Returns 0 or an errno value.
int renameNoReplace(const fs::path& from, const fs::path& to) {
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
    const int e = errno;
    if (e != EINVAL && e != ENOSYS) return e;
    if (::link(from.c_str(), to.c_str()) != 0) return errno;
    ::unlink(from.c_str());
    return 0;
}

void writeAll(int fd, const void* data, std::size_t bytes, const fs::path& blame) {
    const auto* p = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t n = ::write(fd, p, bytes);
        if (n < 0) {
            const int e = errno;
            if (e == EINTR) continue;
            throw systemOutputError(blame, "writing failed", e);
        }
        if (n == 0) throw OutputError(blame, "writing failed: the system wrote nothing");
        p += n;
        bytes -= std::size_t(n);
    }
}

// Why a library's output came out short: libraries that write by name (OpenCV's movie writers,
// VTK, zlib) drop the errno of a failed write, and their file is then only found short. One more
// block written at the end of the temporary file (and cut off again) asks the file system
// itself: a full disk, a quota or a size limit answers with its errno. 0 when it takes it.
int writeRefusal(const fs::path& temporary) {
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return 0;
    struct stat st {};
    ::fstat(fd, &st);
    static const std::array<char, 1 << 16> zeros{};
    int e = ::pwrite(fd, zeros.data(), zeros.size(), st.st_size) == ssize_t(zeros.size()) ? 0 : errno;
    if (e == 0 && ::fsync(fd) != 0) e = errno;  // a file system that reserves blocks only at sync
    if (::ftruncate(fd, st.st_size) != 0 && e == 0) e = errno;
    ::close(fd);
    return e;
}

// Runs a step on the temporary file; an OutputError it throws gets the file system's reason
// when the file system refuses writes now.
template <typename Step>
void withWriteRefusal(const fs::path& temporary, const fs::path& target, Step&& step) {
    try {
        step();
    } catch (const OutputError& e) {
        if (const int refusal = writeRefusal(temporary)) throw systemOutputError(target, e.reason() + "; the file system refuses writes", refusal);
        throw;
    }
}

}  // namespace

fs::path outputFolderOf(const fs::path& target) {
    return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

void checkOutputTarget(const fs::path& target, Overwrite overwrite) {
    if (target.empty() || target.filename().empty() || target.filename() == "." || target.filename() == "..")
        throw OutputError(target, "expected a file name");
    const fs::path folder = outputFolderOf(target);
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0) {
        const int e = errno;
        throw systemOutputError(target, "its folder " + folder.string() + " cannot be used", e);
    }
    if (!S_ISDIR(st.st_mode)) throw OutputError(target, "its folder " + folder.string() + " is not a folder");
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        const int e = errno;
        throw systemOutputError(target, "cannot write in the folder " + folder.string(), e);
    }
    if (::lstat(target.c_str(), &st) == 0) {
        if (overwrite == Overwrite::No)
            throw OutputError(target, std::string("exists already") + (S_ISREG(st.st_mode) ? "" : std::string(" (") + kindOf(st.st_mode) + ")") +
                                          "; not overwriting it (pass --overwrite to replace it)");
        if (!S_ISREG(st.st_mode))
            throw OutputError(target, std::string("is ") + kindOf(st.st_mode) +
                                          "; --overwrite replaces only a regular file (never a folder, never through a link)");
    } else if (const int e = errno; e != ENOENT) {
        throw systemOutputError(target, "cannot check what is there", e);
    }
    if (const auto input = inputAt(target))
        throw OutputError(target, "is an input of this command (" + input->string() + "); not replacing it");
}

void makeOutputFolder(const fs::path& folder) {
    if (folder.empty()) return;
    struct stat st {};
    if (::stat(folder.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode)) throw OutputError(folder, "exists and is not a folder");
        return;
    }
    if (folder.has_parent_path() && folder.parent_path() != folder && folder.relative_path().has_parent_path())
        makeOutputFolder(folder.parent_path());
    if (::mkdir(folder.c_str(), 0777) != 0) {
        const int e = errno;
        if (e != EEXIST) throw systemOutputError(folder, "cannot create the output folder", e);
    }
}

OutputFile::OutputFile(const fs::path& target, Overwrite overwrite) : target_(target), overwrite_(overwrite) {
    checkOutputTarget(target, overwrite);
    temporary_ = temporaryBeside(target);
    // Registered before it exists: a signal right after the open still finds it.
    registration_ = TemporaryRegistration(temporary_, TemporaryRegistration::Kind::File);
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        const int e = errno;
        registration_.release();
        throw systemOutputError(target, "cannot create a temporary file in " + outputFolderOf(target).string(), e);
    }
}

OutputFile::~OutputFile() {
    if (!committed_) discard();
}

void OutputFile::discard() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::unlink(temporary_.c_str());
    registration_.release();
}

void OutputFile::write(const void* data, std::size_t bytes) {
    if (fd_ < 0) throw std::logic_error("OutputFile::write after commit");
    try {
        writeAll(fd_, data, bytes, target_);
    } catch (...) {
        discard();
        throw;
    }
}

void OutputFile::commit(const std::function<void(const fs::path&)>& verify) {
    if (committed_) return;
    if (fd_ < 0) throw std::logic_error("OutputFile::commit after a failure");
    try {
        struct stat ours {}, now {};
        ::fstat(fd_, &ours);
        if (::fsync(fd_) != 0) {
            const int e = errno;
            throw systemOutputError(target_, "cannot sync the written file", e);
        }
        const int closed = ::close(fd_);
        const int e = errno;
        fd_ = -1;
        if (closed != 0) throw systemOutputError(target_, "closing the written file failed", e);
        if (::lstat(temporary_.c_str(), &now) != 0 || !S_ISREG(now.st_mode))
            throw OutputError(target_, "the writer left no file at " + temporary_.string());
        // A library that replaced the file by name wrote another inode than ours.
        if (now.st_ino != ours.st_ino || now.st_dev != ours.st_dev) syncByName(temporary_, target_);
        if (verify) withWriteRefusal(temporary_, target_, [&] { verify(temporary_); });
        checkOutputTarget(target_, overwrite_);
        const int moved = overwrite_ == Overwrite::Yes ? (::rename(temporary_.c_str(), target_.c_str()) == 0 ? 0 : errno)
                                                       : renameNoReplace(temporary_, target_);
        if (moved == EEXIST) throw OutputError(target_, "appeared while it was written; not overwriting it");
        if (moved != 0) throw systemOutputError(target_, "cannot move the written file into place", moved);
    } catch (...) {
        discard();
        throw;
    }
    committed_ = true;
    registration_.release();
    syncFolder(outputFolderOf(target_), target_);
}

void writeOutputFile(const fs::path& target, Overwrite overwrite, std::string_view bytes) {
    OutputFile out(target, overwrite);
    out.write(bytes);
    out.commit();
}

void writeOutputWithLibrary(const fs::path& target, Overwrite overwrite, const std::function<void(const fs::path&)>& write,
                            const std::function<void(const fs::path&)>& verify) {
    OutputFile out(target, overwrite);
    withWriteRefusal(out.temporary(), target, [&] { write(out.temporary()); });
    out.commit([&](const fs::path& temporary) {
        std::error_code ec;
        if (fs::file_size(temporary, ec) == 0 || ec) throw OutputError(target, "the writer produced an empty file");
        if (verify) verify(temporary);
    });
}

OutputFolder::OutputFolder(const fs::path& target) : target_(target) {
    struct stat st {};
    if (::lstat(target.c_str(), &st) == 0)
        throw OutputError(target, "exists already; a folder output is never replaced (move it away or choose another name)");
    checkOutputTarget(target, Overwrite::No);
    temporary_ = temporaryBeside(target);
    registration_ = TemporaryRegistration(temporary_, TemporaryRegistration::Kind::Folder);
    if (::mkdir(temporary_.c_str(), 0777) != 0) {
        const int e = errno;
        registration_.release();
        throw systemOutputError(target, "cannot create a temporary folder in " + outputFolderOf(target).string(), e);
    }
}

OutputFolder::~OutputFolder() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(temporary_, ec);  // our own temporary folder, made by mkdir above
    registration_.release();
}

void OutputFolder::writeFile(const std::string& name, std::string_view bytes) {
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
        throw std::invalid_argument("OutputFolder::writeFile: a plain file name is needed");
    const fs::path file = temporary_ / name;
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        const int e = errno;
        throw systemOutputError(target_ / name, "cannot create the file", e);
    }
    try {
        writeAll(fd, bytes.data(), bytes.size(), target_ / name);
        if (::fsync(fd) != 0) {
            const int e = errno;
            throw systemOutputError(target_ / name, "cannot sync the written file", e);
        }
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) {
        const int e = errno;
        throw systemOutputError(target_ / name, "closing the written file failed", e);
    }
    ++files_;
    bytes_ += bytes.size();
}

void OutputFolder::commit() {
    if (committed_) return;
    std::size_t files = 0;
    std::uintmax_t bytes = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(temporary_, ec)) {
        if (!entry.is_regular_file(ec)) continue;
        ++files;
        bytes += entry.file_size(ec);
    }
    if (ec || files != files_ || bytes != bytes_)
        throw OutputError(target_, "the temporary folder holds " + std::to_string(files) + " file(s) of " + std::to_string(bytes) +
                                       " bytes, expected " + std::to_string(files_) + " of " + std::to_string(bytes_));
    syncFolder(temporary_, target_);
    struct stat st {};
    if (::lstat(target_.c_str(), &st) == 0) throw OutputError(target_, "appeared while it was written; not replacing it");
    if (const int moved = renameNoReplace(temporary_, target_); moved != 0)
        throw systemOutputError(target_, "cannot move the written folder into place", moved);
    committed_ = true;
    registration_.release();
    syncFolder(outputFolderOf(target_), target_);
}

}  // namespace phasecast::io
