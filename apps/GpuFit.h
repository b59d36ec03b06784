// The scene-fits-the-GPU checks live in render/ (render/SceneFit.h), with the GL they query;
// the commands and the viewer call them by these names.
#pragma once

#include "render/SceneFit.h"

namespace phasecast::app {

using render::checkSceneFitsGpu;
using render::checkUploadSucceeded;
using render::minimumTextureBytes;
using render::sceneTextureBytes;

}  // namespace phasecast::app
