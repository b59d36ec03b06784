// Draws landmark markers (fusion/LandmarkMarkers.h) into an annotation draw list: a numbered
// disc per point, coloured by modality (Annotations.h), within the view's box.
#pragma once

#include "annotations/AnnotationLayout.h"
#include "annotations/Annotations.h"

#include <imgui.h>

#include <vector>

namespace phasecast::annotations {

void drawLandmarkMarkers(ImDrawList& dl, const Box& view, ImFont* font, const std::vector<fusion::LandmarkMarker>& markers);

}  // namespace phasecast::annotations
