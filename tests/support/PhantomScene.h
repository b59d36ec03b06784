// The scene most GL tests draw: the procedural beating-heart phantom (fusion::makeHeartPhantom)
// at `size` voxels a side and `phases` phases, in the default scene `phasecast render` gives a
// volume (fusion::sceneForVolume), the camera zoomed by `zoom`.
#pragma once

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "support/SyntheticVolumes.h"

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

// A fused scene with every texture the march reads: the phantom (48^3, 4 phases) and a second,
// oblique volume of the same anatomy with the ultrasound preset, both blending in time, and two
// planes facing the camera (5 frames, blending) in front of and behind the heart.
inline fusion::Scene fusedPhantomScene() {
    fusion::Scene scene = phantomScene(48, 4, 1.6);
    scene.volumes[0].interpolateTime = true;
    fusion::VolumeLayer second;
    second.sequence = sampleOnGrid(obliqueGeometry(), 4, [](const dvec3& p, double phi) {
        return fusion::phantomIntensity(p + dvec3(6, 0, 0), phi);
    });
    second.transferFunction = fusion::TransferFunction::ultrasound(0.0, 40000.0);
    second.transferFunction.unitDistanceMm = 2.0;
    second.interpolateTime = true;
    scene.volumes.push_back(second);
    for (double y : {-20.0, 25.0}) {
        fusion::PlaneLayer p;
        p.name = "US";
        p.images = makePlane(dvec3(0.0, y, 0.0), dvec3(1, 0, 0), dvec3(0, 0, -1), 110.0, 64, 5, false);
        p.opacity = 0.6;
        p.interpolateTime = true;
        scene.planes.push_back(p);
    }
    return scene;
}

}  // namespace phasecast::test
