// One index over every modality of a scene, volumes first, then planes (the order the viewer's
// panels, the script and the docs use): "modality 1" of the phantom is its 3D ultrasound.
#pragma once

#include "fusion/Scene.h"

#include <optional>
#include <string>

namespace phasecast::app {

struct ModalityRef {
    bool plane = false;
    std::size_t index = 0;  // into scene.volumes or scene.planes
};

inline std::size_t modalityCount(const fusion::Scene& s) { return s.volumes.size() + s.planes.size(); }

inline ModalityRef modalityAt(const fusion::Scene& s, std::size_t i) {
    return i < s.volumes.size() ? ModalityRef{false, i} : ModalityRef{true, i - s.volumes.size()};
}

// Index by number or by name; nothing when there is no such modality.
inline std::optional<std::size_t> findModality(const fusion::Scene& s, const std::string& key) {
    for (std::size_t i = 0; i < modalityCount(s); ++i) {
        const ModalityRef m = modalityAt(s, i);
        if ((m.plane ? s.planes[m.index].name : s.volumes[m.index].name) == key) return i;
    }
    std::size_t used = 0;
    try {
        const unsigned long n = std::stoul(key, &used);
        if (used == key.size() && n < modalityCount(s)) return std::size_t(n);
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

// The fields every modality has, whatever its kind.
struct ModalityFields {
    std::string* name;
    double* opacity;
    bool* visible;
    bool* interpolateTime;
    fusion::Registration* registration;
    const fusion::VolumeSequence* sequence;
};

inline ModalityFields fieldsOf(fusion::Scene& s, std::size_t i) {
    const ModalityRef m = modalityAt(s, i);
    if (m.plane) {
        auto& p = s.planes[m.index];
        return {&p.name, &p.opacity, &p.visible, &p.interpolateTime, &p.registration, p.images.get()};
    }
    auto& v = s.volumes[m.index];
    return {&v.name, &v.opacity, &v.visible, &v.interpolateTime, &v.registration, v.sequence.get()};
}

}  // namespace phasecast::app
