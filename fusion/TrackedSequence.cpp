#include "fusion/TrackedSequence.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <set>

namespace phasecast::fusion {

std::optional<std::pair<std::string, std::string>> splitTransformName(const std::string& name) {
    std::size_t found = std::string::npos;
    int count = 0;
    for (std::size_t i = 1; i + 2 < name.size(); ++i)
        if (name[i] == 'T' && name[i + 1] == 'o' && std::isupper(static_cast<unsigned char>(name[i + 2]))) {
            found = i;
            ++count;
        }
    if (count != 1) return std::nullopt;
    return std::make_pair(name.substr(0, found), name.substr(found + 2));
}

std::vector<std::string> TrackedSequence::transformNames() const {
    std::set<std::string> names;
    for (const auto& f : frames)
        for (const auto& [n, t] : f.transforms) names.insert(n);
    for (const auto& [n, m] : staticTransforms) names.insert(n);
    return {names.begin(), names.end()};
}

std::optional<dmat4> TrackedSequence::transform(std::size_t frame, const std::string& from, const std::string& to,
                                                bool* ok) const {
    if (frame >= frames.size()) return std::nullopt;
    struct Edge { std::string next; dmat4 nextFromThis; bool ok; };
    std::map<std::string, std::vector<Edge>> graph;
    const auto add = [&](const std::string& name, const dmat4& toFromFrom, bool linkOk) {
        const auto parts = splitTransformName(name);
        if (!parts) return;
        graph[parts->first].push_back({parts->second, toFromFrom, linkOk});
        graph[parts->second].push_back({parts->first, glm::inverse(toFromFrom), linkOk});
    };
    for (const auto& [n, m] : staticTransforms) add(n, m, true);
    for (const auto& [n, t] : frames[frame].transforms) add(n, t.toFromFrom, t.ok);

    // Breadth-first: the shortest chain of named transforms.
    std::map<std::string, std::pair<dmat4, bool>> reached;
    reached[from] = {dmat4(1.0), true};
    std::deque<std::string> queue{from};
    while (!queue.empty()) {
        const std::string here = queue.front();
        queue.pop_front();
        if (here == to) break;
        const auto [hereFromStart, hereOk] = reached[here];
        for (const Edge& e : graph[here]) {
            if (reached.count(e.next)) continue;
            reached[e.next] = {e.nextFromThis * hereFromStart, hereOk && e.ok};
            queue.push_back(e.next);
        }
    }
    const auto it = reached.find(to);
    if (it == reached.end()) return std::nullopt;
    if (ok) *ok = it->second.second && frames[frame].imageOk;
    return it->second.first;
}

std::optional<dmat4> TrackedSequence::worldFromImage(std::size_t frame, const std::string& world, bool* ok) const {
    return transform(frame, "Image", world, ok);
}

std::optional<dmat4> TrackedSequence::worldFromIndex(std::size_t frame, const std::string& world, bool* ok) const {
    const auto m = worldFromImage(frame, world, ok);
    if (!m) return std::nullopt;
    return *m * images.geometry.worldFromIndex();
}

std::size_t TrackedSequence::okFrameCount(const std::string& world) const {
    std::size_t n = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        bool ok = false;
        if (worldFromImage(f, world, &ok) && ok) ++n;
    }
    return n;
}

}  // namespace phasecast::fusion
