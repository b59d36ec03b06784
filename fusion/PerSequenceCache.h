// A value computed from a volume sequence once and kept while that sequence lives (the default
// window of its slice views, the bounds of its signal): keyed by the sequence's address and
// checked against a weak pointer to it, so that a new sequence at a freed one's address is not
// given the old one's value; entries of sequences that have gone are dropped as it is used.
// Safe to use from several threads (the value may then be computed twice, never mixed up).
#pragma once

#include "fusion/VolumeSequence.h"

#include <map>
#include <memory>
#include <mutex>
#include <optional>

namespace phasecast::fusion {

template <class T>
class PerSequenceCache {
public:
    std::optional<T> find(const std::shared_ptr<const VolumeSequence>& sequence) {
        const std::lock_guard<std::mutex> lock(mutex_);
        std::erase_if(entries_, [](const auto& e) { return e.second.sequence.expired(); });
        const auto it = entries_.find(sequence.get());
        if (it == entries_.end() || it->second.sequence.lock() != sequence) return std::nullopt;
        return it->second.value;
    }
    void keep(const std::shared_ptr<const VolumeSequence>& sequence, T value) {
        const std::lock_guard<std::mutex> lock(mutex_);
        entries_.insert_or_assign(sequence.get(), Entry{sequence, std::move(value)});
    }

private:
    struct Entry {
        std::weak_ptr<const VolumeSequence> sequence;
        T value;
    };
    std::mutex mutex_;
    std::map<const VolumeSequence*, Entry> entries_;
};

}  // namespace phasecast::fusion
