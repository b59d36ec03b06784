#include "bench/BenchScenes.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "fusion/PhantomUltrasound.h"

#include <cstdio>

namespace phasecast::bench {

using namespace fusion;

Scene phantomMrScene(int size, int phases) {
    PhantomOptions po;
    po.size = size;
    po.phases = phases;
    auto seq = std::make_shared<VolumeSequence>(makeHeartPhantom(po, [](int done, int total) {
        std::fprintf(stderr, "\rphantom MR %d/%d", done, total);
        if (done == total) std::fprintf(stderr, "\n");
    }));
    return sceneForVolume(seq, "MR phantom");
}

Scene withPhantomUltrasound(Scene scene, int volumeSize) {
    const SpeckleOptions speckle{true, 1, 1.5};
    const CardiacView apical = phantomApicalFourChamber(), shortAxis = phantomShortAxis();
    scene.planes.push_back(phantomPlaneLayer("apical 4-chamber", simulatePhantomView(apical, 30, speckle)));
    scene.planes.push_back(phantomPlaneLayer("short axis", simulatePhantomView(shortAxis, 24, speckle)));
    PhantomVolumeOptions vo;
    vo.size = volumeSize;
    vo.spacingMm = 120.0 / volumeSize;
    scene.volumes.push_back(phantomUltrasoundLayer(simulatePhantomVolume(vo), vo.spacingMm));
    return scene;
}

}  // namespace phasecast::bench
