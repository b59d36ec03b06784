// A 1D transfer function: control points from a physical value to colour and opacity,
// linearly interpolated, sampled into a table that the GPU and the CPU reference both read.
// Opacity is per reference length `unitDistanceMm`; the ray-caster corrects it for its step.
#pragma once

#include "fusion/Math.h"

#include <string>
#include <vector>

namespace phasecast::fusion {

struct ControlPoint {
    double value = 0.0;            // physical value (after rescale)
    glm::dvec4 rgba{0, 0, 0, 0};   // colour in [0,1], opacity in [0,1]
    bool operator==(const ControlPoint&) const = default;
};

class TransferFunction {
public:
    std::vector<ControlPoint> points;  // kept sorted by value
    double unitDistanceMm = 1.0;

    static constexpr int TableSize = 256;

    // The value range the table covers: from the first to the last control point.
    double lo() const;
    double hi() const;
    // Interpolated colour/opacity at a physical value (clamped at the ends).
    glm::dvec4 evaluate(double value) const;
    // TableSize RGBA entries, entry i at value lo + i/(N-1) * (hi - lo).
    std::vector<glm::vec4> table() const;
    // The table the ray march reads: table()'s colours, with each entry's opacity scaled by the
    // layer's opacity and corrected for the march step, 1 - (1 - a)^(stepMm / unitDistanceMm).
    // Baked once per transfer-function or step change, so no sample pays a pow(); the GPU march,
    // the CPU reference and picking all read this same table (one optical model).
    std::vector<glm::vec4> marchTable(double layerOpacity, double stepMm) const;

    // Window/level: the width and middle of the value range the points span. withWindow places
    // the same shape across [level - window/2, level + window/2] (every point moved linearly).
    double window() const { return hi() - lo(); }
    double level() const { return 0.5 * (lo() + hi()); }
    TransferFunction withWindow(double window, double level) const;

    void sort();
    // Throws std::invalid_argument unless points are finite, in range and at least two.
    void validate() const;

    // Presets for cardiac imaging over a value range [lo, hi] of the data.
    static TransferFunction cardiacMr(double lo, double hi);      // blood bright, myocardium red
    static TransferFunction grayscaleRamp(double lo, double hi);  // linear white ramp, opaque at hi
    static TransferFunction grayscaleMr(double lo, double hi);    // the "grayscale" preset: MR as grey tissue
    static TransferFunction ultrasound(double lo, double hi);     // warm, speckle suppressed
    static std::vector<std::string> presetNames();
    static TransferFunction preset(const std::string& name, double lo, double hi);
    bool operator==(const TransferFunction&) const = default;
};

}  // namespace phasecast::fusion
