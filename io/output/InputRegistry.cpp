#include "io/output/InputRegistry.h"

#include <mutex>
#include <vector>

#include <sys/stat.h>

namespace phasecast::io {

namespace fs = std::filesystem;

namespace {
struct Input {
    fs::path asGiven;
    fs::path resolved;  // links resolved
    dev_t device;
    ino_t inode;
};

struct Registry {
    std::mutex mutex;
    std::vector<Input> inputs;
};

Registry& registry() {
    static Registry r;
    return r;
}

fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::absolute(p, ec).lexically_normal() : r;
}
}  // namespace

void registerInput(const fs::path& file) {
    struct stat st {};
    if (file.empty() || ::stat(file.c_str(), &st) != 0) return;
    Input in{file, resolved(file), st.st_dev, st.st_ino};
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const Input& i : r.inputs)
        if (i.device == in.device && i.inode == in.inode && i.resolved == in.resolved) return;
    r.inputs.push_back(std::move(in));
}

std::optional<fs::path> inputAt(const fs::path& target) {
    struct stat st {};
    const bool exists = ::stat(target.c_str(), &st) == 0;
    const fs::path where = resolved(target);
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const Input& i : r.inputs)
        if ((exists && i.device == st.st_dev && i.inode == st.st_ino) || i.resolved == where) return i.asGiven;
    return std::nullopt;
}

void forgetInput(const fs::path& file) {
    const fs::path where = resolved(file);
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    std::erase_if(r.inputs, [&](const Input& i) { return i.resolved == where; });
}

void forgetInputs() {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    r.inputs.clear();
}

}  // namespace phasecast::io
