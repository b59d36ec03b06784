#include "batch/RenderSlot.h"

#include "render/GlContext.h"

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <sys/file.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace phasecast::app::batch {

std::string RenderSlot::environmentValue(const std::filesystem::path& folder, int jobs) {
    return folder.string() + ":" + std::to_string(jobs);
}

RenderSlot RenderSlot::acquire() {
    const char* env = std::getenv("PHASECAST_BATCH_SLOTS");
    if (!env || !*env) return RenderSlot(-1);
    const std::string value = env;
    const auto colon = value.rfind(':');
    const int jobs = colon == std::string::npos ? 0 : std::atoi(value.c_str() + colon + 1);
    if (jobs < 1) return RenderSlot(-1);
    const std::filesystem::path folder = value.substr(0, colon);
    std::vector<int> fds;
    for (int k = 0; k < jobs; ++k) {
        const int fd = ::open((folder / ("slot-" + std::to_string(k) + ".lock")).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
        if (fd < 0) throw render::ContextError("cannot open the render slot lock in " + folder.string());
        fds.push_back(fd);
    }
    for (;;) {
        for (std::size_t k = 0; k < fds.size(); ++k)
            if (::flock(fds[k], LOCK_EX | LOCK_NB) == 0) {
                for (std::size_t j = 0; j < fds.size(); ++j)
                    if (j != k) ::close(fds[j]);
                return RenderSlot(fds[k]);
            }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

RenderSlot::~RenderSlot() {
    if (fd_ >= 0) ::close(fd_);  // closing drops the flock
}

}  // namespace phasecast::app::batch
