#include "viewer/Script.h"

#include "Options.h"

#include <map>
#include <sstream>

namespace phasecast::app {

namespace {
struct Signature {
    int minArgs, maxArgs;
    const char* usage;
};

const std::map<std::string, Signature>& signatures() {
    static const std::map<std::string, Signature> table = {
        {"play", {0, 0, "play                      start playback"}},
        {"pause", {0, 0, "pause                     stop playback"}},
        {"toggle", {0, 0, "toggle                    play/pause"}},
        {"phase", {1, 1, "phase PHI                 scrub to phase PHI in [0,1) (pauses)"}},
        {"frame", {1, 1, "frame K                   scrub to frame K of the reference modality (pauses)"}},
        {"step", {1, 1, "step +N|-N                step N reference frames forward or back (pauses)"}},
        {"bpm", {1, 1, "bpm X                     heart rate"}},
        {"speed", {1, 1, "speed X                   playback speed factor"}},
        {"loop", {1, 1, "loop on|off               loop playback"}},
        {"opacity", {2, 2, "opacity M X               opacity of modality M (index or name) to X"}},
        {"visible", {2, 2, "visible M on|off          show or hide modality M"}},
        {"interpolate", {2, 2, "interpolate M on|off      temporal interpolation of modality M"}},
        {"preset", {2, 2, "preset M NAME             transfer-function preset of volume M, windowed by its histogram"}},
        {"window", {3, 3, "window M W L              window and level of plane M"}},
        {"colormap", {2, 2, "colormap M gray|hot|cool  colour map of plane M"}},
        {"shading", {2, 2, "shading M on|off          gradient shading of volume M"}},
        {"mode", {1, 1, "mode composite|mip|minip  the 3D render mode"}},
        {"cut", {2, 2, "cut M P|off               cut modality M open along plane P (its own clip plane), or not"}},
        {"view", {1, 1, "view NAME                 anterior, posterior, left, right, superior, inferior"}},
        {"orbit", {2, 2, "orbit AZ EL               orbit the camera by degrees"}},
        {"zoom", {1, 1, "zoom F                    zoom by factor F"}},
        {"reset", {0, 0, "reset                     the camera the scene opened with"}},
        {"clip", {1, 6, "clip off | clip PX PY PZ NX NY NZ   clip plane through P keeping the side N points to"}},
        {"crop", {1, 6, "crop off | crop X0 Y0 Z0 X1 Y1 Z1   crop box in the world (mm)"}},
        {"nudge", {7, 8, "nudge M TX TY TZ RX RY RZ [all|phase]   move modality M (mm, degrees)"}},
        {"landmarks", {1, 1, "landmarks M               modality registered by the landmark pairs"}},
        {"pick", {3, 3, "pick ref|mod X Y          place a landmark at pixel (X, Y) of the capture: a 3D view's first hit, or exactly that point of a slice or plane view"}},
        {"target", {0, 0, "target                    mark the last pair as a target (TRE)"}},
        {"landmark", {2, 6, "landmark delete K | target K on|off | move K ref|mod X Y Z   edit landmark pair K (1-based; LPS mm)"}},
        {"landmark-file", {1, 2, "landmark-file FILE [MOVING.mrk.json]   add the pairs of an MNI .tag (Volumes = 2, the MR first), a pairs text, or the MR's Slicer .mrk.json with the modality's"}},
        {"undo", {0, 0, "undo                      undo the last measurement edit (measuring tool on: key d) or landmark edit"}},
        {"redo", {0, 0, "redo                      redo the last undone measurement edit (measuring tool on) or landmark edit"}},
        {"fit", {0, 1, "fit [accept-poor]         fit the landmark pairs and apply the registration; a poor fit (FRE > 5 mm or TRE > 10 mm) only with accept-poor"}},
        {"measure", {6, 9, "measure NAME line|angle X1 Y1 X2 Y2 [X3 Y3] [phase]   a distance (or angle) between pixels of the capture, picked on the data; 'phase': at the MR frame shown only"}},
        {"unmeasure", {1, 1, "unmeasure NAME            delete measurement NAME"}},
        {"markups", {1, 2, "markups FILE [overwrite]  save the measurements as Slicer markups (.mrk.json)"}},
        {"hover", {2, 2, "hover X Y                 the mouse at window pixel (X, Y): the measurement being placed follows it"}},
        {"measure-table", {1, 2, "measure-table FILE [overwrite]   save each measurement's value at every MR frame (ED/ES marked) as CSV"}},
        {"register", {1, 2, "register M [nmi|lc2]      intensity registration of modality M to the MR, every phase"}},
        {"add", {1, 1, "add FILE                  add a plane, cine or volume file to the open scene"}},
        {"itk", {2, 3, "itk M FILE [overwrite]    save modality M's registration at this phase as ITK"}},
        {"save", {1, 2, "save FILE [overwrite]     save the session as a scene file"}},
        {"open", {1, 1, "open FILE                 open a scene or volume file"}},
        {"screenshot", {1, 3, "screenshot FILE [WxH] [overwrite]   PNG + FILE.json sidecar"}},
        {"movie", {1, 5, "movie FILE [CYCLES] [FPS] [WxH] [overwrite]   MP4/AVI export (waits for it); FPS left out or 0: one frame per acquired phase"}},
        {"capture", {1, 2, "capture FILE [overwrite]  the view at window size with its annotations"}},
        {"grab", {1, 2, "grab FILE [overwrite]     the whole window with its panels (for documentation)"}},
        {"panel", {1, 1, "panel NAME                open a panel: modalities, playback, camera, views, registration, calibration, measurements, export, help"}},
        {"annotations", {1, 1, "annotations on|off        annotations in the view, screenshots and movies"}},
        {"mark", {1, 1, "mark ed|es|clear          the frame shown is end-diastole / end-systole; clear: the data's"}},
        {"layout", {1, 1, "layout 1|1x2|2x2|1+3|plane|cardiac   the views' layout"}},
        {"views", {1, 1, "views V,V,...             the view of each slot: 3d, plane:N, axial, coronal, sagittal, oblique, acquired"}},
        {"cursor", {3, 3, "cursor X Y Z              move the world cursor to (X, Y, Z) mm"}},
        {"click", {2, 2, "click X Y                 a left click at window pixel (X, Y): moves the cursor there (slice view) or to the volume there (3D view of a layout); with the measuring tool on, places its next point"}},
        {"scroll", {3, 3, "scroll X Y N              N wheel notches at window pixel (X, Y): in a slice view, steps the slice"}},
        {"overlay", {2, 3, "overlay M MODE [X]        how modality M goes over the layers below in slice views: blend|checkerboard|fusion|edges|swipe|flicker, X = opacity, square mm, swipe fraction or Hz"}},
        {"drag", {5, 7, "drag M X0 Y0 X1 Y1 [move|rotate] [all|phase]   drag modality M from window pixel (X0, Y0) to (X1, Y1) in the slice or plane view there: move it in the view's plane, or rotate it about the cursor around the view's normal"}},
        {"fan", {4, 4, "fan M apex|left|right|near|far X Y   move a handle of plane M's fan to window pixel (X, Y) of its plane view"}},
        {"scale", {2, 3, "scale M mm-per-px X | depth X | clear   the pixel size of plane M (square pixels), from mm per pixel or the image depth in mm"}},
        {"echo-view", {2, 2, "echo-view M acquired|psax|plax|a4c|a2c   lay plane M out in a standard echo view from the MR's axes, centred on the cursor"}},
        {"rpeak", {1, 2, "rpeak M [K|clear]        mark an R peak on plane M's cine at the frame shown (or frame K of the file), or clear them"}},
        {"beat", {2, 2, "beat M B                  the marked beat of plane M that plays (0: from the first R peak to the second)"}},
        {"key", {1, 1, "key K                     press key K (a letter, a digit, tab or space) as in the window: key m starts a movie as M does"}},
        {"stats", {0, 0, "stats                     print frames, clock, frame shown, GL errors, memory, frames resident and still reading (soak tests)"}},
        {"wait", {1, 1, "wait N                    draw N frames"}},
        {"select", {1, 1, "select M                  select modality M in the Modalities panel (its settings and, for a live plane, its stream)"}},
        {"live", {0, 0, "live                      print each live stream's status: connected, fps, latency, drops, the frame shown and its phase"}},
        {"live-wait", {1, 2, "live-wait N [S]           draw until N images have come on the first live stream and one since is shown, or the newest (at most S seconds, 30 by default)"}},
        {"live-connect", {1, 2, "live-connect on|off [I]   connect or disconnect live stream I (0 by default)"}},
        {"quit", {0, 0, "quit                      close the viewer"}},
    };
    return table;
}
}  // namespace

const std::vector<std::string>& scriptCommandHelp() {
    static const std::vector<std::string> lines = [] {
        std::vector<std::string> out;
        for (const auto& [name, sig] : signatures()) out.push_back(sig.usage);
        return out;
    }();
    return lines;
}

std::vector<ScriptCommand> parseScript(const std::string& text) {
    std::vector<ScriptCommand> out;
    std::string part;
    std::string normalized = text;
    for (char& c : normalized)
        if (c == '\n') c = ';';
    std::stringstream commands(normalized);
    while (std::getline(commands, part, ';')) {
        std::stringstream words(part);
        ScriptCommand c;
        words >> c.name;
        if (c.name.empty()) continue;
        for (std::string w; words >> w;) c.args.push_back(w);
        c.text = part.substr(part.find_first_not_of(" \t"));
        const auto sig = signatures().find(c.name);
        if (sig == signatures().end()) throw UsageError("--script: unknown command '" + c.name + "' (see docs/USER_GUIDE.md)");
        const int n = int(c.args.size());
        if (n < sig->second.minArgs || n > sig->second.maxArgs)
            throw UsageError("--script: '" + c.text + "': expected " + sig->second.usage);
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace phasecast::app
