// Picture-quality controls of the viewer: a volume's window/level, transfer-function file
// save/load and gradient shading; any layer's own clipping (cut open along an ultrasound plane);
// the 3D view's render mode (composite, MIP, MinIP).
#pragma once

#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

namespace phasecast::app {

void drawVolumeQuality(ViewerState& s, std::size_t volumeLayer);
void drawLayerClipping(ViewerState& s, const ModalityRef& m);
void drawRenderMode(ViewerState& s);

}  // namespace phasecast::app
