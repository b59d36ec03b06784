// GPU picture against the CPU reference for one scene at one phase: renders both, prints the
// PSNR, expects >= minPsnr (the render tier's 40 dB: about 2.5 grey levels RMS), no pixel off by
// more than maxDifference, and a picture that shows something, writes both pictures on failure,
// and returns the GPU picture (MaxReferenceDifference: support/ImageCompare.h).
#pragma once

#include "support/ImageCompare.h"

#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace phasecast::test {

struct MatchedPictures {
    fusion::RgbaImage gpu, reference;
};

inline MatchedPictures expectReferenceMatch(const fusion::Scene& scene, double phase, ivec2 size,
                                            const std::string& name, double minPsnr = 40.0,
                                            int maxDifference = MaxReferenceDifference) {
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    const fusion::SceneFrame frame = fusion::frameAt(scene, phase);
    MatchedPictures m{caster.render(scene, frame, gpu, size), render::reference::renderReference(scene, frame, size)};
    const ImageDifference d = compareImages(m.gpu, m.reference);
    std::printf("[ PSNR     ] %s: %.1f dB (max diff %d, mean %.3f)\n", name.c_str(), d.psnr, d.maxDifference, d.meanDifference);
    EXPECT_GT(coveredFraction(m.reference), 0.05) << name << ": the reference shows nothing";
    EXPECT_GE(d.psnr, minPsnr) << name << ": max diff " << d.maxDifference << "; pictures in "
                               << writeFailureImages(name, m.gpu, m.reference);
    EXPECT_LE(d.maxDifference, maxDifference) << name << ": " << d.psnr << " dB; pictures in "
                                              << writeFailureImages(name, m.gpu, m.reference);
    return m;
}

}  // namespace phasecast::test
