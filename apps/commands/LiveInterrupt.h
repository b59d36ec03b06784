// Ctrl-C (SIGINT), SIGTERM and SIGHUP as a request to stop a live command cleanly: blocked in
// this thread and in the threads it starts afterwards (the network threads), then polled, so
// that a recording is closed (its last frames synced, its header written) instead of the
// process dying. Restores the signal mask when it goes.
#pragma once

#include <csignal>

#include <pthread.h>
#include <time.h>

namespace phasecast::app {

class LiveInterrupt {
public:
    LiveInterrupt() {
        sigemptyset(&set_);
        for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set_, s);
        pthread_sigmask(SIG_BLOCK, &set_, &previous_);
    }
    ~LiveInterrupt() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    LiveInterrupt(const LiveInterrupt&) = delete;
    LiveInterrupt& operator=(const LiveInterrupt&) = delete;

    // True once one of the signals has come (it is consumed here, never delivered).
    bool requested() {
        if (signal_ != 0) return true;
        timespec now{0, 0};
        const int s = sigtimedwait(&set_, nullptr, &now);
        if (s > 0) signal_ = s;
        return signal_ != 0;
    }
    int signal() const { return signal_; }

private:
    sigset_t set_{}, previous_{};
    int signal_ = 0;
};

}  // namespace phasecast::app
