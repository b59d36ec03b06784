// Draws measurements (fusion/MeasurementViews.h) into an annotation draw list: a distance as a
// line with end ticks, an angle as its two arms, each with its label and value ("LV 48.2 mm")
// on a dark box beside the line, in MeasurementColour.
#pragma once

#include "annotations/AnnotationLayout.h"

#include "fusion/MeasurementViews.h"

#include <imgui.h>

#include <array>
#include <cstdint>
#include <vector>

namespace phasecast::annotations {

inline constexpr std::array<std::uint8_t, 3> MeasurementColour{255, 230, 60};

// Where a measurement's label is drawn in its view (pixels, rows top-down): its top-left
// corner, beyond the right-hand end of a distance, beside an angle's vertex.
ImVec2 measurementLabelCorner(const fusion::MeasurementOverlay& m, float fontPixels);

void drawMeasurements(ImDrawList& dl, const Box& view, ImFont* font, const std::vector<fusion::MeasurementOverlay>& measurements);

}  // namespace phasecast::annotations
