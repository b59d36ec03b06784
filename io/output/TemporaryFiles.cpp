#include "io/output/TemporaryFiles.h"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <csignal>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace phasecast::io {

namespace {

// Fixed storage: the handler may neither allocate nor lock. A slot's state is published after
// its path is complete, so the handler never reads a half-copied name.
constexpr int SlotCount = 64;
constexpr std::size_t PathBytes = 4096;
enum SlotState : int { Free = 0, Claimed = 1, File = 2, Folder = 3 };
struct Slot {
    std::atomic<int> state{Free};
    char path[PathBytes];
};
Slot slots[SlotCount];

// Empties a folder of plain files and removes it, with system calls only (getdents64 instead of
// readdir, which may allocate).
void removeFolderSafely(const char* path) noexcept {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        alignas(8) char buffer[4096];
        // Passes over the folder until one finds nothing left but "." and "..": entries removed
        // under the cursor may make a pass miss some.
        for (bool removed = true; removed;) {
            removed = false;
            ::lseek(fd, 0, SEEK_SET);
            for (;;) {
                const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
                if (n <= 0) break;
                for (long at = 0; at < n;) {
                    struct Entry {
                        std::uint64_t ino;
                        std::int64_t off;
                        unsigned short reclen;
                        unsigned char type;
                        char name[1];
                    };
                    const auto* e = reinterpret_cast<const Entry*>(buffer + at);
                    if (std::strcmp(e->name, ".") != 0 && std::strcmp(e->name, "..") != 0 && ::unlinkat(fd, e->name, 0) == 0)
                        removed = true;
                    at += e->reclen;
                }
            }
        }
        ::close(fd);
    }
    ::rmdir(path);
}

void onTerminatingSignal(int signal) {
    const int savedErrno = errno;
    removeRegisteredTemporaries();
    errno = savedErrno;
    // The default action, as if we had never caught it (the exit status says which signal).
    std::signal(signal, SIG_DFL);
    ::raise(signal);
}

void installHandlersOnce() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int s : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            ::sigaction(s, nullptr, &old);
            if (old.sa_handler == SIG_IGN) continue;  // e.g. started under nohup: stay immune
            struct sigaction sa {};
            sa.sa_handler = onTerminatingSignal;
            sigemptyset(&sa.sa_mask);
            sa.sa_flags = SA_RESTART;
            ::sigaction(s, &sa, nullptr);
        }
        std::signal(SIGXFSZ, SIG_IGN);
    });
}

}  // namespace

TemporaryRegistration::TemporaryRegistration(const std::filesystem::path& path, Kind kind) {
    const std::string text = std::filesystem::absolute(path).string();
    if (text.size() >= PathBytes) throw std::length_error("temporary path too long: " + text);
    installHandlersOnce();
    for (int i = 0; i < SlotCount; ++i) {
        int expected = Free;
        if (!slots[i].state.compare_exchange_strong(expected, Claimed)) continue;
        std::memcpy(slots[i].path, text.c_str(), text.size() + 1);
        slots[i].state.store(kind == Kind::File ? File : Folder, std::memory_order_release);
        slot_ = i;
        return;
    }
    throw std::length_error("too many temporary outputs at once (" + std::to_string(SlotCount) + ")");
}

TemporaryRegistration& TemporaryRegistration::operator=(TemporaryRegistration&& other) noexcept {
    if (this != &other) {
        release();
        slot_ = other.slot_;
        other.slot_ = -1;
    }
    return *this;
}

void TemporaryRegistration::release() noexcept {
    if (slot_ >= 0) slots[slot_].state.store(Free, std::memory_order_release);
    slot_ = -1;
}

void removeRegisteredTemporaries() noexcept {
    for (Slot& s : slots) {
        const int state = s.state.load(std::memory_order_acquire);
        if (state == File) ::unlink(s.path);
        else if (state == Folder) removeFolderSafely(s.path);
    }
}

int registeredTemporaryCount() noexcept {
    int n = 0;
    for (const Slot& s : slots) n += s.state.load() >= File ? 1 : 0;
    return n;
}

}  // namespace phasecast::io
