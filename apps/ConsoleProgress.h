// Progress of long operations on the terminal: one line, rewritten in place, on stderr.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace phasecast::app {

class ConsoleProgress {
public:
    explicit ConsoleProgress(bool enabled = true) : enabled_(enabled) {}
    ~ConsoleProgress() { finish(); }
    void operator()(double fraction, std::string_view what) {
        if (!enabled_) return;
        const int percent = int(fraction * 100.0 + 0.5);
        if (percent == last_ && what == lastWhat_) return;
        last_ = percent;
        lastWhat_ = std::string(what);
        std::fprintf(stderr, "\r%-40.40s %3d%%", lastWhat_.c_str(), percent);
        std::fflush(stderr);
        open_ = true;
    }
    void finish() {
        if (open_) std::fprintf(stderr, "\n");
        open_ = false;
    }

private:
    bool enabled_;
    bool open_ = false;
    int last_ = -1;
    std::string lastWhat_;
};

}  // namespace phasecast::app
