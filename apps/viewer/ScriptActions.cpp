// What each scripted command does (the list and its syntax are in Script.cpp).
#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "Options.h"
#include "SceneLoading.h"
#include "io/PngWriter.h"

#include <algorithm>
#include <cmath>

namespace phasecast::app {

namespace {
double number(const ScriptCommand& c, std::size_t i) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(c.args.at(i), &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != c.args[i].size() || !std::isfinite(v))
        throw UsageError("--script: '" + c.text + "': expected a number, got '" + c.args[i] + "'");
    return v;
}

bool onOff(const ScriptCommand& c, std::size_t i) {
    const std::string& a = c.args.at(i);
    if (a == "on" || a == "1" || a == "true") return true;
    if (a == "off" || a == "0" || a == "false") return false;
    throw UsageError("--script: '" + c.text + "': expected on or off, got '" + a + "'");
}

std::size_t modality(const ViewerState& s, const ScriptCommand& c, std::size_t i = 0) {
    const auto m = findModality(s.scene, c.args.at(i));
    if (!m) throw UsageError("--script: '" + c.text + "': no modality '" + c.args[i] + "' (0-" +
                             std::to_string(modalityCount(s.scene) - 1) + " or a name)");
    return *m;
}

io::Overwrite overwriteFlag(const ScriptCommand& c, std::size_t i) {
    if (c.args.size() <= i) return io::Overwrite::No;
    if (c.args[i] != "overwrite") throw UsageError("--script: '" + c.text + "': expected 'overwrite', got '" + c.args[i] + "'");
    return io::Overwrite::Yes;
}
}  // namespace

void ScriptRunner::step(ViewerState& s) {
    if (s.movie || s.loader) return;  // a `movie` or `open` runs to its end first
    if (wait_ > 0) {
        --wait_;
        return;
    }
    if (next_ >= commands_.size()) return;
    const ScriptCommand& c = commands_[next_++];
    const std::string& n = c.name;
    fusion::Scene& scene = s.scene;
    if (n == "play") s.clock.play();
    else if (n == "pause") s.clock.pause();
    else if (n == "toggle") s.clock.toggle();
    else if (n == "phase") {
        const double phi = number(c, 0);
        if (!(phi >= 0.0 && phi < 1.0)) throw UsageError("--script: '" + c.text + "': expected a phase in [0,1)");
        scrubPhase(s, phi);
    } else if (n == "frame") {
        const auto& phases = scene.volumes.empty() ? scene.planes[0].images->framePhases : scene.volumes[0].sequence->framePhases;
        const double k = number(c, 0);
        if (!(k >= 0 && k < double(phases.size()) && k == std::floor(k)))
            throw UsageError("--script: '" + c.text + "': no such frame (0-" + std::to_string(phases.size() - 1) + ")");
        scrubPhase(s, phases[std::size_t(k)]);
    } else if (n == "step") {
        const int k = int(number(c, 0));
        for (int i = 0; i < std::abs(k); ++i) stepPhase(s, k > 0 ? +1 : -1);
    } else if (n == "bpm") {
        const double bpm = number(c, 0);
        if (!(bpm > 0 && bpm <= 400)) throw UsageError("--script: '" + c.text + "': expected a heart rate in (0, 400]");
        s.clock.setHeartRate(bpm);
    } else if (n == "speed") s.clock.setSpeed(number(c, 0));
    else if (n == "loop") s.clock.setLoop(onOff(c, 0));
    else if (n == "opacity") {
        const double v = number(c, 1);
        if (!(v >= 0 && v <= 1)) throw UsageError("--script: '" + c.text + "': expected an opacity in [0,1]");
        *fieldsOf(scene, modality(s, c)).opacity = v;
    } else if (n == "visible") *fieldsOf(scene, modality(s, c)).visible = onOff(c, 1);
    else if (n == "interpolate") *fieldsOf(scene, modality(s, c)).interpolateTime = onOff(c, 1);
    else if (n == "preset") {
        const ModalityRef m = modalityAt(scene, modality(s, c));
        if (m.plane) throw UsageError("--script: '" + c.text + "': presets are for volumes");
        fusion::VolumeLayer& v = scene.volumes[m.index];
        const auto [lo, hi] = v.sequence->valueRange();
        try {
            v.transferFunction = fusion::TransferFunction::preset(c.args[1], lo, hi > lo ? hi : lo + 1);
        } catch (const std::invalid_argument& e) {
            throw UsageError("--script: '" + c.text + "': " + e.what());
        }
    } else if (n == "window" || n == "colormap") {
        const ModalityRef m = modalityAt(scene, modality(s, c));
        if (!m.plane) throw UsageError("--script: '" + c.text + "': window/level and colour maps are for planes");
        fusion::PlaneLayer& p = scene.planes[m.index];
        if (n == "window") {
            p.window = number(c, 1);
            p.level = number(c, 2);
        } else if (c.args[1] == "gray") p.colorMap = fusion::ColorMap::Gray;
        else if (c.args[1] == "hot") p.colorMap = fusion::ColorMap::Hot;
        else if (c.args[1] == "cool") p.colorMap = fusion::ColorMap::Cool;
        else throw UsageError("--script: '" + c.text + "': expected gray, hot or cool");
    } else if (n == "view") {
        bool found = false;
        for (int v = 0; v < 6; ++v)
            if (c.args[0] == fusion::anatomicalViewName(fusion::AnatomicalView(v))) {
                applyStandardView(s, fusion::AnatomicalView(v));
                found = true;
            }
        if (!found) throw UsageError("--script: '" + c.text + "': expected anterior, posterior, left, right, superior or inferior");
    } else if (n == "orbit") scene.camera.orbit(number(c, 0), number(c, 1));
    else if (n == "zoom") scene.camera.zoom(number(c, 0));
    else if (n == "reset") scene.camera = s.home;
    else if (n == "clip" || n == "crop") {
        if (c.args.size() == 1 && c.args[0] == "off") {
            if (n == "clip") scene.clipPlanes.clear();
            else scene.cropBox.enabled = false;
        } else if (c.args.size() == 6) {
            const dvec3 a(number(c, 0), number(c, 1), number(c, 2)), b(number(c, 3), number(c, 4), number(c, 5));
            if (n == "clip") {
                if (glm::length(b) == 0.0) throw UsageError("--script: '" + c.text + "': the normal must not be zero");
                scene.clipPlanes = {{a, b, true}};
            } else {
                scene.cropBox = {glm::min(a, b), glm::max(a, b), true};
            }
        } else {
            throw UsageError("--script: '" + c.text + "': expected 'off' or six numbers");
        }
    } else if (n == "nudge") {
        bool all = true;
        if (c.args.size() == 8) {
            if (c.args[7] != "all" && c.args[7] != "phase") throw UsageError("--script: '" + c.text + "': expected all or phase");
            all = c.args[7] == "all";
        }
        nudgeRegistration(s, modality(s, c), {number(c, 1), number(c, 2), number(c, 3)}, {number(c, 4), number(c, 5), number(c, 6)}, all);
    } else if (n == "landmarks") {
        s.landmarks.modality = modality(s, c);
    } else if (n == "pick") {
        if (c.args[0] != "ref" && c.args[0] != "mod") throw UsageError("--script: '" + c.text + "': expected ref or mod");
        if (!pickLandmark(s, c.args[0] == "ref", {number(c, 1), number(c, 2)}))
            throw UsageError("--script: '" + c.text + "': " + s.status.text);
    } else if (n == "target") {
        if (s.landmarks.pairs.empty()) throw UsageError("--script: 'target': no landmark pair yet");
        s.landmarks.pairs.back().target = true;
    } else if (n == "fit") {
        if (!s.landmarks.fit()) throw UsageError("--script: 'fit': " + s.landmarks.message);
        *fieldsOf(scene, s.landmarks.modality).registration = *s.landmarks.fitted;
        char text[96];
        std::snprintf(text, sizeof text, "landmark fit: FRE %.3f mm, TRE %.3f mm", s.landmarks.freMm, s.landmarks.treMm);
        s.report(text);
    } else if (n == "itk") saveRegistrationItk(s, modality(s, c), c.args[1], overwriteFlag(c, 2));
    else if (n == "save") saveSession(s, c.args[0], overwriteFlag(c, 1));
    else if (n == "open") {
        const std::filesystem::path file = c.args[0];
        s.loader = std::make_unique<SceneLoader>([file](const io::Progress& p) { return loadScene(file, p); }, file);
    } else if (n == "screenshot") {
        ivec2 size{0, 0};
        std::size_t next = 1;
        if (c.args.size() > 1 && c.args[1] != "overwrite") {
            size = parseSize(c.args[1]);
            next = 2;
        }
        saveScreenshot(s, c.args[0], size, overwriteFlag(c, next));
    } else if (n == "movie") {
        MovieRequest r;
        r.file = c.args[0];
        std::size_t i = 1;
        if (c.args.size() > i && c.args[i] != "overwrite") r.cycles = number(c, i++);
        if (c.args.size() > i && c.args[i] != "overwrite") r.fps = number(c, i++);
        r.size = s.framebufferSize();
        if (c.args.size() > i && c.args[i] != "overwrite") r.size = parseSize(c.args[i++]);
        r.overwrite = overwriteFlag(c, i);
        startMovie(s, r);
    } else if (n == "capture") {
        io::writePng(s.caster->render(scene, s.currentFrame(), *s.gpu, s.framebufferSize()), c.args[0], overwriteFlag(c, 1));
        s.report("capture: " + c.args[0]);
    } else if (n == "grab") {
        s.pendingGrab = c.args[0];
        s.pendingGrabOverwrite = overwriteFlag(c, 1);
    } else if (n == "panel") {
        static const char* names[] = {"modalities", "playback", "camera", "registration", "export", "help"};
        if (std::find(std::begin(names), std::end(names), c.args[0]) == std::end(names))
            throw UsageError("--script: '" + c.text + "': expected modalities, playback, camera, registration, export or help");
        if (c.args[0] == "help") s.showHelp = true;
        else s.openPanel = c.args[0];
    } else if (n == "wait") wait_ = std::max(0, int(number(c, 0)));
    else if (n == "quit") s.quit = true;
}

}  // namespace phasecast::app
