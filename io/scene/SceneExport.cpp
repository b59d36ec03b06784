#include "io/scene/SceneExport.h"

#include "io/scene/SlicerMarkups.h"
#include "io/scene/MeasurementMarkups.h"

#include "fusion/CardiacEvents.h"
#include "io/scene/ItkTransformFile.h"
#include "io/JsonFields.h"
#include "io/scene/SceneFile.h"
#include "io/meta/SequenceExport.h"

#include <cstdio>
#include <map>
#include <cctype>

namespace phasecast::io {

using namespace fusion;
namespace fs = std::filesystem;

namespace {

// A file-name stem from a layer's name: letters, digits, '-' and '_' kept, the rest '_'.
std::string stem(const std::string& kind, std::size_t index, const std::string& name) {
    std::string s = kind + std::to_string(index);
    if (!name.empty()) s += "-";
    for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
    return s;
}

// A copy whose phases a scene file will carry exactly ("framePhases"), whatever the file says.
std::shared_ptr<const VolumeSequence> withScenePhases(const VolumeSequence& s) {
    auto copy = std::make_shared<VolumeSequence>(s);
    copy->phaseSource = PhaseSource::Scene;
    return copy;
}

// The ITK files of one registration: one per key, "-phaseK" when there are several.
std::vector<std::string> registrationFileNames(const Registration& reg, const std::string& base) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < reg.referenceFromModality.size(); ++k)
        names.push_back(base + (reg.referenceFromModality.size() > 1 ? "-phase" + std::to_string(k) : "") + ".tfm");
    return names;
}

// One ITK file per registration key; the scene names them in place of the inline matrices.
OrderedJson writeRegistration(const Registration& reg, const fs::path& outDir, const std::string& base, Overwrite overwrite,
                              std::vector<fs::path>& written) {
    const std::vector<std::string> files = registrationFileNames(reg, base);
    for (std::size_t k = 0; k < files.size(); ++k) {
        // referenceFromModality = fixedFromMoving: the file holds its inverse, movingFromFixed.
        writeItkTransform(glm::inverse(reg.referenceFromModality[k]), outDir / files[k], overwrite);
        written.push_back(outDir / files[k]);
    }
    OrderedJson o = OrderedJson::object();
    if (reg.phases.empty() && files.size() == 1) {
        o["file"] = files[0];
    } else {
        o["phases"] = reg.phases;
        o["files"] = files;
    }
    return o;
}

// Every file exportScene will write, so that each is checked before the first is written: an
// existing file (without --overwrite), a link, a folder or one of the scene's own sources is
// refused (OutputError, exit 5) with nothing written.
// The scene's landmark pairs as 3D Slicer markups, one file per moving modality: two point
// lists, the reference's ("MR") and the modality's, paired by label ("L1 @0.250": pair 1, picked
// at phase 0.25; a "T" shows a held-out target, which its control points' description marks for
// the reader: io/scene/SlicerMarkups.h), as `phasecast landmarks --moving-markups` reads.
std::map<std::string, std::vector<MarkupList>> landmarkMarkups(const Scene& scene) {
    std::map<std::string, std::vector<MarkupList>> byModality;
    std::map<std::string, int> counts;
    for (const fusion::SceneLandmark& l : scene.landmarks) {
        auto& lists = byModality[l.modality];
        if (lists.empty()) lists = {MarkupList{"MR", {}}, MarkupList{l.modality, {}}};
        char label[64];
        std::snprintf(label, sizeof label, "%s%d @%.3f", l.target ? "T" : "L", ++counts[l.modality], l.phase);
        lists[0].points.push_back({label, l.reference, l.target});
        lists[1].points.push_back({label, l.moving, l.target});
    }
    return byModality;
}

std::string markupsFileName(const std::string& modality) {
    std::string safe;
    for (char c : modality) safe += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
    return "landmarks-" + safe + ".mrk.json";
}

constexpr const char* MeasurementsFile = "measurements.mrk.json";

void checkExportTargets(const Scene& scene, const fs::path& outDir, Overwrite overwrite) {
    std::vector<fs::path> targets;
    const auto addRegistration = [&](const Registration& reg, const std::string& base) {
        if (reg.isIdentity()) return;
        for (const std::string& name : registrationFileNames(reg, base)) targets.push_back(outDir / name);
    };
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        const std::string base = stem("volume", i, scene.volumes[i].name);
        targets.push_back(outDir / (base + ".seq.nrrd"));
        addRegistration(scene.volumes[i].registration, base);
    }
    for (std::size_t i = 0; i < scene.planes.size(); ++i) {
        const std::string base = stem("plane", i, scene.planes[i].name);
        targets.push_back(outDir / (base + ".igs.mha"));
        addRegistration(scene.planes[i].registration, base);
    }
    for (const auto& [modality, lists] : landmarkMarkups(scene)) targets.push_back(outDir / markupsFileName(modality));
    if (!scene.measurements.empty()) targets.push_back(outDir / MeasurementsFile);
    targets.push_back(outDir / "scene.json");
    for (const fs::path& target : targets) checkOutputTarget(target, overwrite);
}

}  // namespace

ExportedScene exportScene(const Scene& scene, const fs::path& outDir, Overwrite overwrite) {
    makeOutputFolder(outDir);
    checkExportTargets(scene, outDir, overwrite);
    ExportedScene out;
    out.scene = outDir / "scene.json";
    const double sceneCycleMs = scene.playback.bpm > 0.0 ? 60000.0 / scene.playback.bpm : 1000.0;
    // A sequence whose file gave its own cycle (an echo's frame time over its clip, a trigger
    // time's RR) keeps its own times: the echo's 76 ms frames are 76 ms apart in the PLUS file,
    // not tenths of the MR's cycle (issue 22). The others are fractions of the scene's.
    const auto cycleOf = [&](const VolumeSequence& s) { return s.cycleMs > 0.0 ? s.cycleMs : sceneCycleMs; };

    Scene exported = scene;
    // ED/ES as the scene has them (the user's, the data's: an ACDC Info.cfg beside the NIfTI,
    // gating): the data's do not travel with the Slicer and PLUS files, so the exported scene
    // states them as phases.
    const CardiacEventPhases events = cardiacEventPhases(scene);
    exported.playback.endDiastolePhase = events.endDiastole;
    exported.playback.endSystolePhase = events.endSystole;
    std::vector<std::pair<std::size_t, OrderedJson>> registrations;  // modality index -> file form
    for (std::size_t i = 0; i < exported.volumes.size(); ++i) {
        VolumeLayer& v = exported.volumes[i];
        const std::string base = stem("volume", i, v.name);
        const fs::path file = outDir / (base + ".seq.nrrd");
        writeSlicerSequence(*v.sequence, file, cycleOf(*v.sequence), overwrite);
        out.files.push_back(file);
        v.source = fs::absolute(file).string();
        v.sequence = withScenePhases(*v.sequence);
        if (!v.registration.isIdentity()) registrations.push_back({i, writeRegistration(v.registration, outDir, base, overwrite, out.files)});
    }
    for (std::size_t i = 0; i < exported.planes.size(); ++i) {
        PlaneLayer& p = exported.planes[i];
        const std::string base = stem("plane", i, p.name);
        const fs::path file = outDir / (base + ".igs.mha");
        const std::vector<dmat4> poses = p.worldFromImage.empty() ? std::vector<dmat4>{dmat4(1.0)} : p.worldFromImage;
        writePlusSequence(*p.images, poses, file, cycleOf(*p.images), overwrite);
        // A fan's depths are mm at the images' pixel size, and the PLUS file's pixels are its
        // Image frame's units: square pixels of s mm keep their fan at depths / s. (Oblong pixels
        // would need an elliptic fan: their depths stay as they were; docs/FILE_FORMATS.md.)
        const dvec3 pixel = p.images->geometry.spacing;
        if (p.sector == SectorMode::Fan && pixel.x == pixel.y) {
            p.fan.nearMm /= pixel.x;
            p.fan.farMm /= pixel.x;
        }
        out.files.push_back(file);
        p.source = fs::absolute(file).string();
        p.images = withScenePhases(*p.images);
        p.worldFromImage.clear();
        p.tracking = PoseTracking{true, "", "Reference"};
        // The user's calibration is in the file now: the pixel size in ImageToReference (PLUS's
        // Image frame is pixels), the marked beat as the frames written with their phases
        // ("framePhases"). Kept in the scene, the scale would apply a second time.
        p.calibration = {};
        p.sourceImages.reset();
        if (!p.registration.isIdentity())
            registrations.push_back({exported.volumes.size() + i, writeRegistration(p.registration, outDir, base, overwrite, out.files)});
    }

    for (const auto& [modality, lists] : landmarkMarkups(scene)) {
        const fs::path file = outDir / markupsFileName(modality);
        writeSlicerMarkups(lists, file, overwrite);
        out.files.push_back(file);
    }

    // Distances and angles as Slicer line and angle markups (one markup per phase of a per-phase
    // one); the scene file keeps them too, with their phases.
    if (!scene.measurements.empty()) {
        const fs::path file = outDir / MeasurementsFile;
        writeMeasurementMarkups(scene.measurements, file, overwrite);
        out.files.push_back(file);
    }

    // The scene as writeScene would write it, with the registrations named by their files.
    OrderedJson root = OrderedJson::parse(sceneToJsonText(exported, out.scene));
    for (const auto& [index, form] : registrations) root["modalities"][index]["registration"] = form;
    const std::string text = prettyJson(root);
    writeOutputFile(out.scene, overwrite, text);
    out.files.push_back(out.scene);
    return out;
}

}  // namespace phasecast::io
