// A bounded ring between a producer thread (a network connection) and one consumer (the render
// loop, a recorder): push never waits and never grows the ring past its capacity; when it is
// full the oldest item goes and is counted as dropped. The consumer takes what is there without
// waiting (takeAll, takeNewest), or waits with a deadline (waitTake). Plain C++: no GL, no
// network, so the render side and the tests use it alike.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace phasecast::fusion {

template <typename T>
class LiveRing {
public:
    explicit LiveRing(std::size_t capacity) : capacity_(capacity) {
        if (capacity == 0) throw std::invalid_argument("LiveRing: capacity must be at least 1");
    }

    // Adds an item; drops (and counts) the oldest one when the ring is full.
    void push(T item) {
        {
            std::lock_guard lock(mutex_);
            if (items_.size() == capacity_) {
                items_.pop_front();
                ++dropped_;
            }
            items_.push_back(std::move(item));
            ++pushed_;
        }
        ready_.notify_one();
    }

    // Everything queued, oldest first; the ring is empty afterwards.
    std::vector<T> takeAll() {
        std::lock_guard lock(mutex_);
        return drain();
    }

    // Only the newest item; the older ones are dropped (and counted): what a display wants.
    std::optional<T> takeNewest() {
        std::lock_guard lock(mutex_);
        if (items_.empty()) return std::nullopt;
        dropped_ += items_.size() - 1;
        T newest = std::move(items_.back());
        items_.clear();
        return newest;
    }

    // Waits until something is queued or `timeout` passes, then takes everything queued.
    std::vector<T> waitTake(std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        ready_.wait_for(lock, timeout, [&] { return !items_.empty(); });
        return drain();
    }

    std::size_t capacity() const { return capacity_; }
    std::size_t size() const {
        std::lock_guard lock(mutex_);
        return items_.size();
    }
    std::uint64_t dropped() const {
        std::lock_guard lock(mutex_);
        return dropped_;
    }
    std::uint64_t pushed() const {
        std::lock_guard lock(mutex_);
        return pushed_;
    }

private:
    std::vector<T> drain() {
        std::vector<T> out;
        out.reserve(items_.size());
        for (T& item : items_) out.push_back(std::move(item));
        items_.clear();
        return out;
    }

    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<T> items_;
    std::uint64_t dropped_ = 0;
    std::uint64_t pushed_ = 0;
};

}  // namespace phasecast::fusion
