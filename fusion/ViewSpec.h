// What a view shows and the world cursor that links the views: plain data without the scene
// (the scene holds them in its Workspace; fusion/Views.h computes their geometry).
#pragma once

#include "fusion/Math.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

enum class ViewKind { ThreeD, Plane, Axial, Coronal, Sagittal, Oblique, Acquired };

struct ViewSpec {
    ViewKind kind = ViewKind::ThreeD;
    int plane = 0;  // plane layer index, for ViewKind::Plane

    bool isSlice() const { return kind != ViewKind::ThreeD; }
    // "3d", "plane:0", "axial", ...: what --views and the scene file take.
    std::string name() const;
    // A name safe in file paths: "plane:0" becomes "plane-0" (a colon is not allowed on every
    // file system); the others are their name.
    std::string fileName() const;
    // Parses a view name; nothing when it is not one.
    static std::optional<ViewSpec> parse(const std::string& name);
    bool operator==(const ViewSpec&) const = default;
};

// Parses a comma-separated list of view names ("3d,plane:0,axial"); throws
// std::invalid_argument naming the bad entry.
std::vector<ViewSpec> parseViewList(const std::string& list);

// Per-view settings that the user changes: zoom (1 = the scene fitted), pan in mm on the screen
// axes, and for `oblique` the orientation of the slice.
struct ViewState {
    ViewSpec spec;
    double zoom = 1.0;
    dvec2 panMm{0.0};
    dvec3 obliqueNormal = glm::normalize(dvec3(0.0, -0.5, 0.866));  // axial tilted 30 degrees
    dvec3 obliqueUp{0.0, 0.0, 1.0};  // projected onto the slice plane
    bool operator==(const ViewState&) const = default;
};

// The world point the slice views pass through: a crosshair in every slice view.
struct WorldCursor {
    dvec3 world{0.0};
    bool operator==(const WorldCursor&) const = default;
};

}  // namespace phasecast::fusion
