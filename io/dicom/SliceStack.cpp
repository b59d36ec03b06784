#include "io/dicom/SliceStack.h"

#include "io/InputError.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace phasecast::io {

using namespace fusion;

namespace {
constexpr const char* kPositionTag = "(0020,0032) Image Position (Patient)";
constexpr const char* kOrientationTag = "(0020,0037) Image Orientation (Patient)";

// Slices further apart than this along the normal are distinct; within it, the same slice.
constexpr double kSameSliceMm = 1e-3;
// The pitch may vary by this much (relative) before the stack counts as non-uniform: scanners
// write positions with 5-6 significant digits.
constexpr double kPitchTolerance = 0.01;

std::string mm(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v << " mm";
    return s.str();
}
}  // namespace

double distanceAlong(const dvec3& position, const dvec3& normal) { return glm::dot(position, normal); }

dvec3 sliceNormal(const SlicePlane& plane, const std::filesystem::path& file) {
    const double lr = glm::length(plane.rowDirection), lc = glm::length(plane.columnDirection);
    if (!(std::abs(lr - 1.0) < 1e-3 && std::abs(lc - 1.0) < 1e-3))
        throw InputError(file, kOrientationTag, "the row and column directions must be unit vectors");
    if (std::abs(glm::dot(plane.rowDirection, plane.columnDirection)) > 1e-3)
        throw InputError(file, kOrientationTag, "the row and column directions are not perpendicular");
    return glm::normalize(glm::cross(plane.rowDirection, plane.columnDirection));
}

SliceStack stackSlices(const std::vector<dvec3>& positions, const SlicePlane& plane, double singleSliceSpacing,
                       const std::filesystem::path& file) {
    if (positions.empty()) throw InputError(file, kPositionTag, "no slice to stack");
    if (!(plane.pixelSpacing.x > 0.0 && plane.pixelSpacing.y > 0.0 && std::isfinite(plane.pixelSpacing.x) &&
          std::isfinite(plane.pixelSpacing.y)))
        throw InputError(file, "(0028,0030) Pixel Spacing", "must be two positive numbers");
    const dvec3 normal = sliceNormal(plane, file);
    // Orthonormalize: small rounding in the stored cosines would otherwise fail validation.
    const dvec3 row = glm::normalize(plane.rowDirection);
    const dvec3 column = glm::normalize(glm::cross(normal, row));

    SliceStack stack;
    stack.order.resize(positions.size());
    std::iota(stack.order.begin(), stack.order.end(), std::size_t(0));
    std::sort(stack.order.begin(), stack.order.end(), [&](std::size_t a, std::size_t b) {
        return distanceAlong(positions[a], normal) < distanceAlong(positions[b], normal);
    });

    double pitch = singleSliceSpacing > 0.0 ? singleSliceSpacing : 1.0;
    const std::size_t n = positions.size();
    if (n > 1) {
        const double first = distanceAlong(positions[stack.order.front()], normal);
        const double last = distanceAlong(positions[stack.order.back()], normal);
        pitch = (last - first) / double(n - 1);
        for (std::size_t z = 1; z < n; ++z) {
            const double step = distanceAlong(positions[stack.order[z]], normal) -
                                distanceAlong(positions[stack.order[z - 1]], normal);
            if (step < kSameSliceMm)
                throw InputError(file, kPositionTag, "two slices share the position " + mm(distanceAlong(positions[stack.order[z]], normal)) +
                                                         " along the normal");
            if (std::abs(step - pitch) > kPitchTolerance * pitch)
                throw InputError(file, kPositionTag, "the slices are not evenly spaced: a step of " + mm(step) +
                                                         " where the mean is " + mm(pitch) + " (a missing slice?)");
        }
        // Every slice must sit on the line through the first along the normal: a stack sheared
        // sideways (gantry tilt) does not fit a grid with these axes.
        const dvec3 origin = positions[stack.order.front()];
        for (std::size_t z = 1; z < n; ++z) {
            const dvec3 offset = positions[stack.order[z]] - origin;
            const dvec3 sideways = offset - normal * glm::dot(offset, normal);
            if (glm::length(sideways) > std::max(0.01, 0.01 * pitch))
                throw InputError(file, kPositionTag, "the slices are shifted sideways by " + mm(glm::length(sideways)) +
                                                         " (tilted or sheared stack), not a regular grid");
        }
    }

    VolumeGeometry& g = stack.geometry;
    g.dims = ivec3(plane.columns, plane.rows, int(n));
    g.spacing = dvec3(plane.pixelSpacing.x, plane.pixelSpacing.y, pitch);
    g.origin = positions[stack.order.front()];
    g.direction = dmat3(row, column, normal);
    return stack;
}

}  // namespace phasecast::io
