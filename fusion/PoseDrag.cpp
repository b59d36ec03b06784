#include "fusion/PoseDrag.h"

#include "fusion/PhaseMapping.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

dmat4 dragTranslation(const SliceGeometry& view, dvec2 fromPixel, dvec2 toPixel) {
    return glm::translate(dmat4(1.0), view.worldAt(toPixel) - view.worldAt(fromPixel));
}

double dragAngle(const SliceGeometry& view, const dvec3& pivot, dvec2 fromPixel, dvec2 toPixel) {
    const dvec2 centre = view.pixelAt(pivot);
    const dvec2 a = fromPixel - centre, b = toPixel - centre;
    if (glm::length(a) == 0.0 || glm::length(b) == 0.0) return 0.0;
    // Pixel rows grow downwards: the screen's counter-clockwise angle is the negated one of
    // the (x right, y down) pixel frame.
    double angle = -(std::atan2(b.y, b.x) - std::atan2(a.y, a.x));
    const double pi = 3.14159265358979323846;
    if (angle > pi) angle -= 2.0 * pi;
    if (angle < -pi) angle += 2.0 * pi;
    return angle;
}

dmat4 rotationAbout(const dvec3& pivot, const dvec3& axis, double radians) {
    return glm::translate(dmat4(1.0), pivot) * glm::rotate(dmat4(1.0), radians, glm::normalize(axis)) *
           glm::translate(dmat4(1.0), -pivot);
}

dmat4 dragRotation(const SliceGeometry& view, const dvec3& pivot, dvec2 fromPixel, dvec2 toPixel) {
    return rotationAbout(pivot, view.normal(), dragAngle(view, pivot, fromPixel, toPixel));
}

Registration movedRegistration(const Registration& registration, const dmat4& motion, std::optional<double> phase,
                               const std::vector<double>& referenceFramePhases) {
    if (!phase || referenceFramePhases.empty()) {
        Registration out = registration;
        if (out.isIdentity()) {
            out.phases = {0.0};
            out.referenceFromModality = {dmat4(1.0)};
        }
        for (dmat4& key : out.referenceFromModality) key = motion * key;
        return out;
    }
    // One key per reference frame, ascending (Registration::validate), each what it was.
    std::vector<double> phases = referenceFramePhases;
    std::sort(phases.begin(), phases.end());
    phases.erase(std::unique(phases.begin(), phases.end()), phases.end());
    Registration out;
    for (double phi : phases) {
        out.phases.push_back(phi);
        out.referenceFromModality.push_back(registration.at(phi));
    }
    const std::size_t k = nearestFrame(out.phases, *phase);
    out.referenceFromModality[k] = motion * out.referenceFromModality[k];
    return out;
}

}  // namespace phasecast::fusion
