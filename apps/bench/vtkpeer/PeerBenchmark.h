// The VTK peer's two modes, timed like phasecast's (apps/bench/Benchmark.h) on the same scene:
//   vtk-static   one phase, the same vtkImageData every frame;
//   vtk-swapped  the mapper's input set to the next phase's vtkImageData every frame, as 3D
//                Slicer's sequence browser does (VTK re-uploads the volume each time).
// GPU time from timer queries around vtkRenderWindow::Render(), wall time up to its glFinish.
// The report also carries the PSNR of VTK's picture of the first phase against phasecast's.
#pragma once

#include "bench/Benchmark.h"
#include "fusion/Image.h"
#include "fusion/Scene.h"

#include <functional>
#include <string>
#include <vector>

namespace phasecast::bench {

const std::vector<std::string>& vtkPeerModes();

struct PeerOptions {
    ivec2 size{1920, 1080};
    int frames = 200;
    int warmup = 20;
    std::vector<std::string> modes = vtkPeerModes();
};

struct PeerPictures {
    fusion::RgbaImage phasecast, vtk;  // the first phase, rows top-down
};

// phasecast's picture of reference frame k (its own GPU scene, freed on return).
fusion::RgbaImage phasecastPicture(const fusion::Scene& scene, std::size_t k, ivec2 size);
// PSNR over RGB in dB (infinity for equal pictures, 0 for different sizes), over every pixel or
// only over the foreground: the pixels that are not pure background (black) in either picture,
// so that a small heart on a large black picture does not lift the figure.
struct PictureDifference {
    double psnrDb = 0.0, foregroundPsnrDb = 0.0;
    double foregroundFraction = 0.0;  // of the picture's pixels
};
PictureDifference comparePictures(const fusion::RgbaImage& a, const fusion::RgbaImage& b);

// Needs the current GL 4.5 context; `makeCurrent` restores it when VTK asks.
BenchReport runVtkPeer(const fusion::Scene& scene, const PeerOptions& options, std::function<void()> makeCurrent,
                       PeerPictures& pictures);

}  // namespace phasecast::bench
