#include "fusion/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

double TransferFunction::lo() const { return points.empty() ? 0.0 : points.front().value; }
double TransferFunction::hi() const { return points.empty() ? 1.0 : points.back().value; }

glm::dvec4 TransferFunction::evaluate(double value) const {
    if (points.empty()) return {0, 0, 0, 0};
    if (value <= points.front().value) return points.front().rgba;
    if (value >= points.back().value) return points.back().rgba;
    const auto it = std::upper_bound(points.begin(), points.end(), value,
                                     [](double v, const ControlPoint& p) { return v < p.value; });
    const ControlPoint& b = *it;
    const ControlPoint& a = *(it - 1);
    const double w = (b.value > a.value) ? (value - a.value) / (b.value - a.value) : 0.0;
    return glm::mix(a.rgba, b.rgba, w);
}

std::vector<glm::vec4> TransferFunction::table() const {
    std::vector<glm::vec4> t(TableSize);
    const double l = lo(), h = hi();
    for (int i = 0; i < TableSize; ++i)
        t[i] = glm::vec4(evaluate(l + (h - l) * double(i) / double(TableSize - 1)));
    return t;
}

std::vector<glm::vec4> TransferFunction::marchTable(double layerOpacity, double stepMm) const {
    std::vector<glm::vec4> t = table();
    const double exponent = stepMm / unitDistanceMm;
    for (glm::vec4& e : t) {
        const double a = std::clamp(double(e.a) * layerOpacity, 0.0, 1.0);
        e.a = float(1.0 - std::pow(1.0 - a, exponent));
    }
    return t;
}

TransferFunction TransferFunction::withWindow(double window, double level) const {
    TransferFunction out = *this;
    const double oldLo = lo(), oldWindow = this->window();
    for (ControlPoint& p : out.points)
        p.value = oldWindow > 0.0 ? level - 0.5 * window + (p.value - oldLo) / oldWindow * window : level;
    return out;
}

void TransferFunction::sort() {
    std::stable_sort(points.begin(), points.end(),
                     [](const ControlPoint& a, const ControlPoint& b) { return a.value < b.value; });
}

void TransferFunction::validate() const {
    if (points.size() < 2) throw std::invalid_argument("points: at least two control points expected");
    for (const auto& p : points) {
        if (!std::isfinite(p.value)) throw std::invalid_argument("points: value must be finite");
        for (int c = 0; c < 4; ++c)
            if (!(p.rgba[c] >= 0.0 && p.rgba[c] <= 1.0))
                throw std::invalid_argument("points: colour and opacity must lie in [0,1]");
    }
    for (std::size_t i = 1; i < points.size(); ++i)
        if (points[i].value < points[i - 1].value) throw std::invalid_argument("points: values must ascend");
    if (!(points.back().value > points.front().value))
        throw std::invalid_argument("points: the value range is empty");
    if (!(std::isfinite(unitDistanceMm) && unitDistanceMm > 0.0))
        throw std::invalid_argument("unitDistanceMm: must be positive");
}

TransferFunction TransferFunction::cardiacMr(double lo, double hi) {
    // Bright-blood SSFP: blood pool brightest, myocardium intermediate, lung/air dark.
    const auto at = [&](double f) { return lo + f * (hi - lo); };
    TransferFunction tf;
    tf.points = {{at(0.00), {0.0, 0.0, 0.0, 0.0}},  {at(0.18), {0.0, 0.0, 0.0, 0.0}},
                 {at(0.30), {0.55, 0.10, 0.08, 0.10}}, {at(0.45), {0.80, 0.25, 0.18, 0.25}},
                 {at(0.62), {0.95, 0.75, 0.55, 0.05}}, {at(0.80), {1.00, 0.95, 0.85, 0.35}},
                 {at(1.00), {1.00, 1.00, 1.00, 0.60}}};
    return tf;
}

TransferFunction TransferFunction::grayscaleRamp(double lo, double hi) {
    TransferFunction tf;
    tf.points = {{lo, {0.0, 0.0, 0.0, 0.0}}, {hi, {1.0, 1.0, 1.0, 1.0}}};
    return tf;
}

TransferFunction TransferFunction::grayscaleMr(double lo, double hi) {
    // Grey by signal, opacity rising from above the noise floor of air and lung, so that a cine
    // reads as tissue (wall grey, blood pool white) rather than as one opaque body surface.
    const auto at = [&](double f) { return lo + f * (hi - lo); };
    TransferFunction tf;
    tf.points = {{at(0.00), {0.0, 0.0, 0.0, 0.0}}, {at(0.20), {0.20, 0.20, 0.20, 0.0}},
                 {at(0.45), {0.55, 0.55, 0.55, 0.12}}, {at(0.75), {0.85, 0.85, 0.85, 0.30}},
                 {at(1.00), {1.0, 1.0, 1.0, 0.55}}};
    return tf;
}

TransferFunction TransferFunction::ultrasound(double lo, double hi) {
    const auto at = [&](double f) { return lo + f * (hi - lo); };
    TransferFunction tf;
    tf.points = {{at(0.0), {0.0, 0.0, 0.0, 0.0}}, {at(0.25), {0.0, 0.0, 0.0, 0.0}},
                 {at(0.5), {0.95, 0.75, 0.40, 0.15}}, {at(1.0), {1.0, 0.95, 0.80, 0.6}}};
    return tf;
}

std::vector<std::string> TransferFunction::presetNames() { return {"cardiac-mr", "grayscale", "ultrasound"}; }

TransferFunction TransferFunction::preset(const std::string& name, double lo, double hi) {
    if (name == "cardiac-mr") return cardiacMr(lo, hi);
    if (name == "grayscale") return grayscaleMr(lo, hi);
    if (name == "ultrasound") return ultrasound(lo, hi);
    throw std::invalid_argument("preset: unknown transfer-function preset '" + name + "'");
}

}  // namespace phasecast::fusion
