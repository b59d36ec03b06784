#include "io/AtomicFile.h"

#include "io/InputError.h"

#include <atomic>
#include <unistd.h>

namespace phasecast::io {

void writeAtomically(const std::filesystem::path& target, Overwrite overwrite,
                     const std::function<void(const std::filesystem::path&)>& write) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (overwrite == Overwrite::No && fs::exists(target, ec))
        throw InputError(target, "", "exists already; not overwriting it (pass --overwrite to replace it)");
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(dir, ec)) throw InputError(target, "", "the folder " + dir.string() + " does not exist");
    static std::atomic<unsigned> counter{0};
    // Keep the whole file name last: writers choose the format by it (.png, .nii.gz).
    const fs::path tmp = dir / (".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "." +
                                target.filename().string());
    try {
        write(tmp);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    if (!fs::exists(tmp, ec)) throw InputError(target, "", "the writer produced no file");
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(target, "", "cannot move the written file into place: " + ec.message());
    }
}

}  // namespace phasecast::io
