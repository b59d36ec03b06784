// The scenes the benchmark measures, built in memory (no files, no io): the MR phantom alone,
// and the same MR with two simulated ultrasound planes (apical four-chamber, short axis) and a
// simulated 3D ultrasound sequence registered per phase, as in `phasecast phantom`.
#pragma once

#include "fusion/Scene.h"

namespace phasecast::bench {

fusion::Scene phantomMrScene(int size, int phases);
// Adds the ultrasound modalities of the phantom demo to an MR phantom scene.
fusion::Scene withPhantomUltrasound(fusion::Scene mrScene, int volumeSize = 96);

}  // namespace phasecast::bench
