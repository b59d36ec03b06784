#include "io/SceneExport.h"

#include "io/InputError.h"
#include "io/ItkTransformFile.h"
#include "io/JsonFields.h"
#include "io/SceneFile.h"
#include "io/SequenceExport.h"

#include <fstream>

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

// One ITK file per registration key; the scene names them in place of the inline matrices.
OrderedJson writeRegistration(const Registration& reg, const fs::path& outDir, const std::string& base, Overwrite overwrite,
                              std::vector<fs::path>& written) {
    OrderedJson files = OrderedJson::array();
    for (std::size_t k = 0; k < reg.referenceFromModality.size(); ++k) {
        const std::string name = base + (reg.referenceFromModality.size() > 1 ? "-phase" + std::to_string(k) : "") + ".tfm";
        // referenceFromModality = fixedFromMoving: the file holds its inverse, movingFromFixed.
        writeItkTransform(glm::inverse(reg.referenceFromModality[k]), outDir / name, overwrite);
        written.push_back(outDir / name);
        files.push_back(name);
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

}  // namespace

ExportedScene exportScene(const Scene& scene, const fs::path& outDir, Overwrite overwrite) {
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (!fs::is_directory(outDir, ec)) throw InputError(outDir, "--out", "cannot create the folder");
    ExportedScene out;
    out.scene = outDir / "scene.json";
    const double cycleMs = scene.playback.bpm > 0.0 ? 60000.0 / scene.playback.bpm : 1000.0;

    Scene exported = scene;
    std::vector<std::pair<std::size_t, OrderedJson>> registrations;  // modality index -> file form
    for (std::size_t i = 0; i < exported.volumes.size(); ++i) {
        VolumeLayer& v = exported.volumes[i];
        const std::string base = stem("volume", i, v.name);
        const fs::path file = outDir / (base + ".seq.nrrd");
        writeSlicerSequence(*v.sequence, file, cycleMs, overwrite);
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
        writePlusSequence(*p.images, poses, file, cycleMs, overwrite);
        out.files.push_back(file);
        p.source = fs::absolute(file).string();
        p.images = withScenePhases(*p.images);
        p.worldFromImage.clear();
        p.tracking = PoseTracking{true, "", "Reference"};
        if (!p.registration.isIdentity())
            registrations.push_back({exported.volumes.size() + i, writeRegistration(p.registration, outDir, base, overwrite, out.files)});
    }

    // The scene as writeScene would write it, with the registrations named by their files.
    OrderedJson root = OrderedJson::parse(sceneToJsonText(exported, out.scene));
    for (const auto& [index, form] : registrations) root["modalities"][index]["registration"] = form;
    const std::string text = prettyJson(root);
    writeAtomically(out.scene, overwrite, [&](const fs::path& tmp) {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        f.close();
        if (!f) throw InputError(out.scene, "", "writing failed (disk full or not writable?)");
    });
    out.files.push_back(out.scene);
    return out;
}

}  // namespace phasecast::io
