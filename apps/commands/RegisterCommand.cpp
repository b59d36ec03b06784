// phasecast register SCENE --moving NAME [--phases all|K] [--init T.tfm] [--metric mind|lc2|nmi] [--accept-poor] [--gpu]
// --out T.tfm: intensity-based rigid (or similarity) registration of one ultrasound layer to
// the scene's reference MR at each phase (fusion/registration/PhaseRegistration). Writes one
// ITK transform per registered phase (MR as the fixed image, as Slicer expects), the whole
// per-phase registration as a phase transform list, and the scene with the new registration;
// prints, per phase, the metric before and after, the change in mm and degrees, and the verdict
// (fusion/registration/RegistrationVerdict: search bounds, capture range, overlap, landmark
// FRE/TRE). A poor key is refused: without --accept-poor nothing is written and the exit code
// is 6 (PoorRegistrationExit).
#include "Commands.h"
#include "commands/CommandLine.h"

#include "ConsoleProgress.h"
#include "Log.h"
#include "Options.h"
#include "SceneLoading.h"

#include "fusion/Landmarks.h"
#include "fusion/registration/PhaseRegistration.h"
#include "io/InputError.h"
#include "io/scene/ItkTransformFile.h"
#include "io/scene/PhaseTransformList.h"
#include "io/scene/SceneFile.h"
#include "io/output/OutputFile.h"
#include "render/GlContext.h"
#include "render/RegistrationMetricPass.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

namespace phasecast::app {

namespace fs = std::filesystem;

namespace {

struct Outputs {
    std::vector<fs::path> transforms;  // one per registered key
    fs::path phaseList;                // empty for a single key
    fs::path scene;
};

Outputs outputPaths(const RegisterArgs& args, const std::vector<std::size_t>& keys) {
    Outputs o;
    const fs::path stem = args.out.parent_path() / args.out.stem();
    const std::string ext = args.out.has_extension() ? args.out.extension().string() : ".tfm";
    if (keys.size() == 1) {
        o.transforms.push_back(args.out);
    } else {
        for (const std::size_t k : keys) o.transforms.push_back(fs::path(stem.string() + "_" + std::to_string(k) + ext));
        o.phaseList = fs::path(stem.string() + ".phases.json");
    }
    o.scene = args.sceneOut.empty() ? fs::path(stem.string() + ".scene.json") : args.sceneOut;
    std::vector<fs::path> all = o.transforms;
    all.push_back(o.scene);
    if (!o.phaseList.empty()) all.push_back(o.phaseList);
    // Before the work, not after it: a refused target is io::OutputError (exit 5), as the
    // writers would throw at the end.
    for (const fs::path& p : all) io::checkOutputTarget(p, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    return o;
}

nlohmann::ordered_json optionalMm(const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); }

nlohmann::ordered_json verdictJson(const fusion::PhaseResult& r, const fusion::VerdictOptions& o) {
    const fusion::RegistrationVerdict& v = r.fit.verdict;
    return {{"poor", v.poor()},
            {"summary", v.summary(r.fit.translationMm, r.fit.rotationDegrees, o)},
            {"hitBounds", v.hitBounds},
            {"beyondCaptureRange", v.beyondCaptureRange},
            {"metricTooLow", v.metricTooLow},
            {"lostOverlap", v.lostOverlap},
            {"landmarksWorse", v.landmarksWorse},
            {"freBeforeMm", optionalMm(v.landmarks.freBeforeMm)},
            {"freAfterMm", optionalMm(v.landmarks.freAfterMm)},
            {"treBeforeMm", optionalMm(v.landmarks.treBeforeMm)},
            {"treAfterMm", optionalMm(v.landmarks.treAfterMm)},
            {"applied", r.applied}};
}

nlohmann::ordered_json resultJson(std::size_t key, const fusion::PhaseResult& r, const fs::path& file, const fusion::VerdictOptions& o) {
    return {{"key", key},
            {"phase", r.key.phase},
            {"movingFrame", r.key.movingFrame},
            {"referenceFrame", r.key.referenceFrame},
            {"metricBefore", r.fit.metricBefore},
            {"metricAfter", r.fit.metricAfter},
            {"translationMm", r.fit.translationMm},
            {"rotationDegrees", r.fit.rotationDegrees},
            {"scale", r.fit.scale},
            {"evaluations", r.fit.evaluations},
            {"seconds", r.fit.seconds},
            {"verdict", verdictJson(r, o)},
            {"transform", file.string()}};
}

// "FRE 1.2 -> 0.9 mm, TRE 2.0 -> 1.1 mm" where the scene has pairs, else "".
std::string landmarkText(const fusion::LandmarkErrors& l) {
    std::string text;
    char buffer[96];
    if (l.freBeforeMm) {
        std::snprintf(buffer, sizeof buffer, "FRE %.1f -> %.1f mm", *l.freBeforeMm, *l.freAfterMm);
        text += buffer;
    }
    if (l.treBeforeMm) {
        std::snprintf(buffer, sizeof buffer, "%sTRE %.1f -> %.1f mm", text.empty() ? "" : ", ", *l.treBeforeMm, *l.treAfterMm);
        text += buffer;
    }
    return text;
}

void printTable(const fusion::LayerRegistration& result, const std::vector<std::size_t>& selected, const fusion::VerdictOptions& o) {
    std::printf("%4s %7s %5s %10s %10s %9s %9s %7s  %s\n", "key", "phase", "MR", "before", "after", "mm", "degrees", "s", "verdict");
    for (std::size_t i = 0; i < result.results.size(); ++i) {
        const fusion::PhaseResult& r = result.results[i];
        const std::string landmarks = landmarkText(r.fit.verdict.landmarks);
        std::printf("%4zu %7.4f %5zu %10.5f %10.5f %9.3f %9.3f %7.2f  %s%s%s\n", selected[i], r.key.phase, r.key.referenceFrame,
                    r.fit.metricBefore, r.fit.metricAfter, r.fit.translationMm, r.fit.rotationDegrees, r.fit.seconds,
                    r.fit.verdict.summary(r.fit.translationMm, r.fit.rotationDegrees, o).c_str(), landmarks.empty() ? "" : "; ",
                    landmarks.c_str());
    }
}

// The rigid fit of every landmark pair of the moving layer kept in the scene (all phases pooled;
// targets left out).
dmat4 landmarkStart(const fusion::Scene& scene, const RegisterArgs& args) {
    fusion::LandmarkPairs pairs;
    for (const fusion::SceneLandmark& l : scene.landmarks)
        if (l.modality == args.moving && !l.target) pairs.a.push_back(l.reference), pairs.b.push_back(l.moving);
    try {
        return fusion::fitLandmarks(pairs).aFromB;
    } catch (const std::invalid_argument& e) {
        throw io::InputError(args.scene, "/landmarks", std::string("--from-landmarks: ") + e.what());
    }
}

}  // namespace

namespace {
// The names --moving takes in this scene, for the refusal of one that is not there.
std::string movingLayerNames(const fusion::Scene& scene) {
    std::string names;
    for (const auto& p : scene.planes) names += (names.empty() ? "" : ", ") + ("'" + p.name + "'");
    for (std::size_t i = 1; i < scene.volumes.size(); ++i) names += (names.empty() ? "" : ", ") + ("'" + scene.volumes[i].name + "'");
    return names.empty() ? "; the scene has none to register (only its reference volume '" +
                               (scene.volumes.empty() ? std::string() : scene.volumes[0].name) + "')"
                         : "; the scene has " + names;
}
}  // namespace

namespace {
// The layer --moving names (a plane, or a volume other than the reference).
fusion::MovingLayer movingLayer(const fusion::Scene& scene, const RegisterArgs& args) {
    const std::optional<fusion::MovingLayer> layer = fusion::findMovingLayer(scene, args.moving);
    if (!layer && scene.volumes.size() + scene.planes.size() < 2)
        throw io::InputError(args.scene, "", "register needs a scene of the reference MR and the layer to move ('" + args.moving +
                                                 "'): this file holds one modality; write a scene file with both (docs/SCENE_FORMAT.md)");
    if (!layer) throw io::InputError(args.scene, "", "no plane or (non-reference) volume layer named '" + args.moving + "'" + movingLayerNames(scene));
    return *layer;
}

// The keys --phases selects of the layer's registration keys.
std::vector<std::size_t> selectedKeys(const fusion::Scene& scene, const fusion::MovingLayer& layer, const RegisterArgs& args) {
    std::vector<fusion::PhaseKey> keys;
    try {
        keys = fusion::registrationKeys(scene, layer);
    } catch (const std::invalid_argument& e) {
        throw io::InputError(args.scene, "", e.what());
    }
    return parsePhases(args.phases, keys.size());
}

// --init or --from-landmarks; none: the scene's pose.
std::optional<dmat4> startPose(const fusion::Scene& scene, const RegisterArgs& args) {
    std::optional<dmat4> start;
    // The file holds movingFromFixed with the MR fixed: the layer's referenceFromModality is its inverse.
    if (!args.init.empty()) {
        const io::ItkTransform init = io::readItkTransform(args.init);
        io::requireRigid(init, args.init, args.similarity);  // a mirror or a shear is no start for a rigid result
        start = init.fixedFromMoving();
    }
    if (args.fromLandmarks) start = landmarkStart(scene, args);
    return start;
}

fusion::IntensityRegistrationOptions registrationOptions(const fusion::Scene& scene, const fusion::MovingLayer& layer,
                                                         const RegisterArgs& args) {
    const auto metric = fusion::registrationMetricFromName(args.metric);
    if (!metric) throw UsageError("--metric: expected lc2, mind or nmi");
    fusion::IntensityRegistrationOptions options;
    try {
        options = fusion::layerRegistrationOptions(scene, layer, *metric);
    } catch (const std::invalid_argument& e) {
        throw io::InputError(args.scene, "", e.what());
    }
    options.similarity = args.similarity;
    return options;
}

// The layer's keys registered; with --gpu, the metric's evaluations in compute passes (the
// context made here outlives the pass and the registration).
fusion::LayerRegistration registerKeys(const fusion::Scene& scene, const fusion::MovingLayer& layer, const std::vector<std::size_t>& selected,
                                       const std::optional<dmat4>& start, fusion::IntensityRegistrationOptions options,
                                       const RegisterArgs& args) {
    std::unique_ptr<render::HeadlessContext> context;
    std::unique_ptr<render::RegistrationMetricPass> gpuMetric;
    if (args.gpu) {
        if (options.metric != fusion::RegistrationMetric::Mind) throw UsageError("--gpu: the GPU metric is MIND-SSC (--metric mind)");
        context = render::HeadlessContext::create();
        render::requireGl45();
        gpuMetric = std::make_unique<render::RegistrationMetricPass>();
        options.evaluator = gpuMetric.get();
    }
    fusion::LayerPolicy policy;
    policy.acceptPoor = args.acceptPoor;
    ConsoleProgress progress(!args.quiet);
    progress(0.0, "registering " + args.moving);
    fusion::LayerRegistration result;
    try {
        result = fusion::registerLayer(scene, layer, selected, start, options,
                                       [&](std::size_t done, std::size_t total, const fusion::PhaseResult&) {
                                           progress(double(done) / double(total),
                                                    "registering " + args.moving + " " + std::to_string(done) + "/" + std::to_string(total));
                                       },
                                       policy);
    } catch (const std::invalid_argument& e) {
        throw io::InputError(args.scene, "", e.what());
    }
    progress.finish();
    return result;
}

// The per-key results as JSON; `transforms` empty where nothing was written.
nlohmann::ordered_json resultsJson(const fusion::LayerRegistration& result, const std::vector<std::size_t>& selected,
                                   const std::vector<fs::path>& transforms, const fusion::VerdictOptions& verdict) {
    nlohmann::ordered_json phases = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < result.results.size(); ++i)
        phases.push_back(resultJson(selected[i], result.results[i], transforms.empty() ? fs::path() : transforms[i], verdict));
    return phases;
}

// Refused: nothing is written, and the verdicts say why.
int refusePoor(const fusion::LayerRegistration& result, const std::vector<std::size_t>& selected,
               const fusion::IntensityRegistrationOptions& options, std::size_t poor, const RegisterArgs& args) {
    if (args.json) {
        nlohmann::ordered_json out{{"moving", args.moving}, {"metric", fusion::registrationMetricName(options.metric)},
                                   {"refused", true}, {"phases", resultsJson(result, selected, {}, options.verdict)}};
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        printTable(result, selected, options.verdict);
    }
    log::error("phasecast: register: {} of {} key(s) poor (see the verdict column); nothing written. Rerun with "
               "--accept-poor to apply them anyway, or start closer (--init, --from-landmarks) or leave those keys out "
               "(--phases)",
               poor, result.results.size());
    return PoorRegistrationExit;
}

// The transforms, the phase list and the scene with the layer's new registration.
void writeResults(fusion::Scene& scene, const fusion::MovingLayer& layer, const fusion::LayerRegistration& result,
                  const Outputs& outputs, const RegisterArgs& args) {
    const io::Overwrite overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    for (std::size_t i = 0; i < result.results.size(); ++i)
        io::writeItkTransform(glm::inverse(result.results[i].fit.referenceFromModality), outputs.transforms[i], overwrite);
    if (!outputs.phaseList.empty()) io::writePhaseTransformList(result.registration, outputs.phaseList, overwrite);
    (layer.plane ? scene.planes[layer.index].registration : scene.volumes[layer.index].registration) = result.registration;
    io::writeScene(scene, outputs.scene, overwrite);
}

void reportWritten(const fusion::LayerRegistration& result, const std::vector<std::size_t>& selected,
                   const fusion::IntensityRegistrationOptions& options, const Outputs& outputs, std::size_t poor,
                   const RegisterArgs& args) {
    if (args.json) {
        nlohmann::ordered_json out{{"moving", args.moving}, {"metric", fusion::registrationMetricName(options.metric)},
                                   {"similarity", args.similarity}, {"refused", false},
                                   {"phases", resultsJson(result, selected, outputs.transforms, options.verdict)},
                                   {"phaseList", outputs.phaseList.string()}, {"scene", outputs.scene.string()}};
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    printTable(result, selected, options.verdict);
    if (poor > 0) std::printf("%zu poor key(s) applied as asked (--accept-poor)\n", poor);
    std::printf("metric %s; wrote %zu transform file(s)%s%s and %s\n", fusion::registrationMetricName(options.metric),
                outputs.transforms.size(), outputs.phaseList.empty() ? "" : ", ", outputs.phaseList.string().c_str(),
                outputs.scene.string().c_str());
}
}  // namespace

int runRegister(const RegisterArgs& args) {
    // A scene file, or an image file made into a scene as `render` does (one modality alone).
    fusion::Scene scene = loadScene(args.scene);
    warnPlanesWithoutScale(scene);
    const fusion::MovingLayer layer = movingLayer(scene, args);
    const std::vector<std::size_t> selected = selectedKeys(scene, layer, args);
    const Outputs outputs = outputPaths(args, selected);
    const std::optional<dmat4> start = startPose(scene, args);
    const fusion::IntensityRegistrationOptions options = registrationOptions(scene, layer, args);
    const fusion::LayerRegistration result = registerKeys(scene, layer, selected, start, options, args);
    std::size_t poor = 0;
    for (const fusion::PhaseResult& r : result.results) poor += r.fit.verdict.poor();
    if (poor > 0 && !args.acceptPoor) return refusePoor(result, selected, options, poor, args);
    writeResults(scene, layer, result, outputs, args);
    reportWritten(result, selected, options, outputs, poor, args);
    return 0;
}

Command addRegisterCommand(CLI::App& cli) {
    auto args = std::make_shared<RegisterArgs>();
    RegisterArgs& a = *args;
    auto* cmd = cli.add_subcommand("register", "intensity-based rigid registration of an ultrasound layer to the MR, per phase");
    cmd->add_option("scene", a.scene, "scene file (.json)")->required();
    cmd->add_option("--moving", a.moving, "name of the plane or volume layer to register")->required();
    cmd->add_option("--phases", a.phases, "keys of the moving layer: all, 3, 0-9, 0,5,10-12")->capture_default_str();
    cmd->add_option("--init", a.init, "ITK transform file (MR as fixed image) to start from; default: the scene's pose");
    cmd->add_flag("--from-landmarks", a.fromLandmarks, "start from the rigid fit of the scene's landmark pairs of --moving")->excludes("--init");
    cmd->add_option("--metric", a.metric, "similarity metric: lc2 (MR-US), mind (MIND-SSC), nmi (same contrast)")
        ->check(CLI::IsMember({"lc2", "mind", "nmi"}))
        ->capture_default_str();
    cmd->add_flag("--accept-poor", a.acceptPoor, "apply and write keys whose verdict is poor (else: nothing written, exit 6)");
    cmd->add_flag("--gpu", a.gpu, "evaluate the metric (mind) in compute shaders on the GPU; the same optimiser");
    cmd->add_flag("--similarity", a.similarity, "also fit one isotropic scale");
    cmd->add_option("--out", a.out, "ITK transform file T.tfm (several phases: T_K.tfm each and T.phases.json)")->required();
    cmd->add_option("--scene-out", a.sceneOut, "the updated scene (default: beside --out, STEM.scene.json)");
    cmd->add_flag("--json", a.json, "print the per-phase results as JSON");
    cmd->add_flag("--overwrite", a.overwrite, "replace existing output files");
    cmd->add_flag("--quiet", a.quiet, "no progress output");
    return {cmd, [args] { return runRegister(*args); }};
}

}  // namespace phasecast::app
