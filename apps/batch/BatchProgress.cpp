#include "batch/BatchProgress.h"

#include "Log.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace phasecast::app::batch {

BatchProgress::BatchProgress(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled && log::progressShown()), tty_(::isatty(2) != 0), started_(std::chrono::steady_clock::now()) {}

std::string BatchProgress::describe(std::size_t done, std::size_t total, double elapsed) {
    char buf[160];
    if (done == 0 || elapsed <= 0.0) {
        std::snprintf(buf, sizeof buf, "%zu/%zu items", done, total);
        return buf;
    }
    const double perMinute = 60.0 * double(done) / elapsed;
    const long left = std::lround(double(total - done) * elapsed / double(done));
    std::snprintf(buf, sizeof buf, "%zu/%zu items, %.2f items/min, ETA %ldm %02lds", done, total, perMinute, left / 60, left % 60);
    return buf;
}

void BatchProgress::finished(const ItemOutcome& o) {
    ++done_;
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const std::string status = describe(done_, total_, elapsed);
    if (tty_) {
        constexpr int Width = 30;
        const int filled = total_ ? int(Width * done_ / total_) : Width;
        std::fprintf(stderr, "\r[%s%s] %s  %-24.24s", std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(Width - filled), '.').c_str(), status.c_str(), o.id.c_str());
        open_ = true;
        if (o.status == ItemStatus::Failed) {
            std::fprintf(stderr, "\n");
            log::warn("{} failed: {}", o.id, o.reason);
            open_ = false;
        }
    } else {
        log::info("batch: {} {} in {:.1f} s{}{}; {}", o.id, statusName(o.status), o.seconds, o.reason.empty() ? "" : ": ", o.reason,
                  status);
    }
    std::fflush(stderr);
}

void BatchProgress::close() {
    if (open_) std::fprintf(stderr, "\n");
    open_ = false;
}

}  // namespace phasecast::app::batch
