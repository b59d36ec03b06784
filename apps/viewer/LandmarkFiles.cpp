// Landmark pairs from the files of the field into the viewer (the script's `landmark-file`, the
// Registration panel's *load pairs*): MNI .tag files (IBIS, MINC, CustusX, RESECT; Volumes = 2,
// the MR's point first, RAS on disk), 3D Slicer .mrk.json (the MR's, with the moving modality's
// beside it, paired by label) and phasecast's pairs text. Each file's pairs join the pairs of
// the landmark modality at the reference frame shown, as one step of the undo history.
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "fusion/PhaseMapping.h"
#include "io/InputError.h"
#include "io/scene/LandmarkFile.h"
#include "io/scene/MniTagFile.h"
#include "io/scene/SlicerMarkups.h"

namespace phasecast::app {

namespace {

bool isMarkups(const std::filesystem::path& p) {
    const std::string name = p.filename().string();
    return name.size() > 9 && name.compare(name.size() - 9, 9, ".mrk.json") == 0;
}

io::LandmarkFile readPairs(const std::filesystem::path& file, const std::filesystem::path& moving) {
    if (io::isMniTagFile(file)) return io::mniTagPairs(io::readMniTagFile(file), file);
    if (isMarkups(file)) {
        if (moving.empty()) throw io::InputError(file, "", "a Slicer .mrk.json of the MR needs the moving modality's .mrk.json beside it");
        const auto mr = io::readSlicerMarkups(file), us = io::readSlicerMarkups(moving);
        if (mr.empty()) throw io::InputError(file, "/markups", "no point list (\"Fiducial\") in the file");
        if (us.empty()) throw io::InputError(moving, "/markups", "no point list (\"Fiducial\") in the file");
        return io::pairByLabel(mr[0], us[0], moving);
    }
    return io::readLandmarkPairs(file);
}

}  // namespace

void loadLandmarkFile(ViewerState& s, const std::filesystem::path& file, const std::filesystem::path& moving) {
    Landmarking& l = s.landmarks;
    if (l.modality == 0 || l.modality >= modalityCount(s.scene))
        throw io::InputError(file, "", "choose the modality the pairs move first (the Registration panel, script `landmarks M`)");
    const io::LandmarkFile pairs = readPairs(file, moving);
    const auto& phases = s.scene.referenceSequence()->framePhases;
    const double phase = phases[fusion::nearestFrame(phases, s.clock.phase())];
    std::vector<LandmarkPair> before = l.pairs;
    l.beginEdit(before);
    for (const fusion::LandmarkPairs* set : {&pairs.fit, &pairs.heldOut})
        for (std::size_t i = 0; i < set->a.size(); ++i) l.pairs.push_back({phase, set->a[i], set->b[i], set == &pairs.heldOut});
    l.endEdit("load " + std::to_string(pairs.fit.a.size() + pairs.heldOut.a.size()) + " pairs from " + file.filename().string());
    s.report("landmarks: " + std::to_string(pairs.fit.a.size()) + " pairs to fit and " + std::to_string(pairs.heldOut.a.size()) +
             " targets from " + file.string() + " for " + *fieldsOf(s.scene, l.modality).name);
}

}  // namespace phasecast::app
