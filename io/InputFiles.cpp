#include "io/InputFiles.h"

#include "io/InputError.h"
#include "io/output/InputRegistry.h"

#include <algorithm>
#include <cerrno>
#include <system_error>

#include <sys/stat.h>

namespace phasecast::io {

namespace fs = std::filesystem;

namespace {
// Empty when `file` is a regular file, else what it is instead.
std::string notRegularReason(const fs::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) {
        const int e = errno;
        struct stat link {};
        if (e == ENOENT && ::lstat(file.c_str(), &link) == 0) return "a symbolic link to nothing (no such file)";
        return e == ENOENT ? std::string("no such file") : "cannot be reached: " + std::error_code(e, std::generic_category()).message();
    }
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return "a folder, expected a file";
    if (S_ISFIFO(st.st_mode)) return "a FIFO, not a regular file";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device, not a regular file";
    if (S_ISSOCK(st.st_mode)) return "a socket, not a regular file";
    return "not a regular file";
}

// "is a FIFO, ..." or "no such file" as a sentence's end.
std::string asPredicate(const std::string& reason) {
    if (reason.rfind("no such", 0) == 0 || reason.rfind("a symbolic", 0) == 0 || reason.rfind("cannot", 0) == 0) return reason;
    std::string text = "is ";
    text.append(reason);
    return text;
}

bool isInside(const fs::path& file, const fs::path& folder) {
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f) {
        if (d->empty()) continue;  // a trailing separator
        if (f == file.end() || *f != *d) return false;
    }
    return f != file.end();
}
}  // namespace

void requireRegularFile(const fs::path& file, const std::string& field) {
    const std::string reason = notRegularReason(file);
    if (reason.empty()) return;
    throw InputError(file, field, asPredicate(reason));
}

fs::path resolveDetachedData(const fs::path& header, const fs::path& candidate, const std::string& field) {
    const fs::path relative = candidate.lexically_relative(header.parent_path());
    std::string named = "'";
    named.append((relative.empty() ? candidate : relative).string().substr(0, 200)).append("'");
    std::error_code ec;
    const fs::path folder = fs::canonical(fs::absolute(header).parent_path(), ec);
    if (ec) throw InputError(header, field, "the header's folder cannot be resolved: " + ec.message());
    const auto outside = [&](const fs::path& where) {
        return InputError(header, field, named + " lies at " + where.string() + ", outside the header's folder " + folder.string() +
                                             " (detached data must lie in the header's folder or below it)");
    };
    // Lexically first (a name that climbs out is refused whether or not it exists), then with
    // the links resolved.
    const fs::path lexical = (folder / candidate.lexically_relative(header.parent_path())).lexically_normal();
    if (!candidate.is_absolute() && !isInside(lexical, folder)) throw outside(lexical);
    if (const std::string reason = notRegularReason(candidate); !reason.empty())
        throw InputError(header, field, named + ": " + asPredicate(reason));
    const fs::path data = fs::canonical(candidate, ec);
    if (ec) throw InputError(header, field, named + ": cannot be resolved: " + ec.message());
    if (!isInside(data, folder)) throw outside(data);
    registerInput(data);
    return data;
}

}  // namespace phasecast::io
