// The scene most GL tests draw: the procedural beating-heart phantom (fusion::makeHeartPhantom)
// at `size` voxels a side and `phases` phases, in the default scene `phasecast render` gives a
// volume (fusion::sceneForVolume), the camera zoomed by `zoom`.
#pragma once

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"

#include <memory>

namespace phasecast::test {

inline fusion::Scene phantomScene(int size, int phases, double zoom = 1.0) {
    fusion::PhantomOptions o;
    o.size = size;
    o.phases = phases;
    fusion::Scene scene = fusion::sceneForVolume(std::make_shared<fusion::VolumeSequence>(fusion::makeHeartPhantom(o)));
    if (zoom != 1.0) scene.camera.zoom(zoom);
    return scene;
}

}  // namespace phasecast::test
