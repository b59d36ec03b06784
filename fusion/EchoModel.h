// How tissue looks in simulated echo: a piecewise-linear map from a source value normalized over
// its window (0 = the window's low end, 1 its high end) to echo brightness in [0,1]. The default
// suits bright-blood (SSFP) cine MR and the phantom: air and lung dark, soft tissue grey,
// myocardium bright, blood dark (anechoic), so that a plane cut from the MR reads as an echo.
// `sourceContrast` keeps the source's own contrast (brightness = normalized value).
#pragma once

#include "fusion/Math.h"

#include <vector>

namespace phasecast::fusion {

struct EchoModel {
    // (normalized source value, brightness), ascending in value.
    std::vector<dvec2> points = {{0.00, 0.02}, {0.06, 0.04}, {0.12, 0.30}, {0.25, 0.60},
                                 {0.45, 0.85}, {0.62, 0.20}, {0.80, 0.06}, {1.00, 0.05}};

    static EchoModel sourceContrast() { return EchoModel{{{0.0, 0.0}, {1.0, 1.0}}}; }
    // Brightness at a normalized value (clamped to the ends).
    double brightness(double normalizedValue) const;
};

}  // namespace phasecast::fusion
