// phasecast landmarks PAIRS [--out FILE.tfm] [--similarity]: the rigid (or similarity)
// transform that best aligns ultrasound landmarks onto their MR partners, its FRE and, with
// held-out pairs, its TRE in mm; written as an ITK transform file that 3D Slicer reads.
#include "Commands.h"

#include "fusion/Landmarks.h"
#include "io/ItkTransformFile.h"
#include "io/LandmarkFile.h"
#include "io/output/InputRegistry.h"

#include <cstdio>

namespace phasecast::app {

int runLandmarks(const LandmarkArgs& args) {
    io::registerInput(args.pairs);
    if (!args.out.empty()) io::checkOutputTarget(args.out, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    const io::LandmarkFile pairs = io::readLandmarkPairs(args.pairs);
    const fusion::LandmarkFitResult fit =
        fusion::fitLandmarks(pairs.fit, args.similarity ? fusion::LandmarkFit::Similarity : fusion::LandmarkFit::Rigid);
    std::printf("fitted %zu pairs (%s): FRE %.3f mm", pairs.fit.a.size(), args.similarity ? "similarity" : "rigid", fit.freMm);
    if (!pairs.heldOut.a.empty())
        std::printf(", TRE %.3f mm over %zu held-out pairs", fusion::registrationErrorMm(fit.aFromB, pairs.heldOut),
                    pairs.heldOut.a.size());
    if (args.similarity) std::printf(", scale %.5f", fit.scale);
    std::printf("\nreferenceFromModality (MR from US):\n");
    for (int r = 0; r < 4; ++r)
        std::printf("  %12.6f %12.6f %12.6f %12.6f\n", fit.aFromB[0][r], fit.aFromB[1][r], fit.aFromB[2][r], fit.aFromB[3][r]);
    if (!args.out.empty()) {
        // ITK (and Slicer, with the MR as fixed image) stores the resampling direction: it maps
        // fixed (MR) points to moving (US) points, the inverse of referenceFromModality.
        io::writeItkTransform(glm::inverse(fit.aFromB), args.out, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
        std::printf("wrote %s\n", args.out.string().c_str());
    }
    return 0;
}

}  // namespace phasecast::app
