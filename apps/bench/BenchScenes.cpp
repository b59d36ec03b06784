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
    for (const CardiacView& view : {phantomApicalFourChamber(), phantomShortAxis()}) {
        PlaneLayer p;
        p.name = view.name;
        p.images = std::make_shared<const VolumeSequence>(simulatePhantomView(view, view.name == "short-axis" ? 24 : 30, speckle));
        p.window = 254.0;
        p.level = 128.0;
        p.opacity = 0.85;
        scene.planes.push_back(std::move(p));
    }
    PhantomVolumeOptions vo;
    vo.size = volumeSize;
    vo.spacingMm = 120.0 / volumeSize;
    SimulatedUltrasoundVolume us = simulatePhantomVolume(vo);
    VolumeLayer v;
    v.name = "3D ultrasound";
    v.transferFunction = TransferFunction::ultrasound(0.0, 255.0);
    v.transferFunction.unitDistanceMm = vo.spacingMm;
    v.opacity = 0.6;
    v.registration = us.registration;
    v.sequence = std::make_shared<const VolumeSequence>(std::move(us.sequence));
    scene.volumes.push_back(std::move(v));
    return scene;
}

}  // namespace phasecast::bench
