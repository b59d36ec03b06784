// What `phasecast render` and every `phasecast batch` item make from a loaded scene: one PNG
// per selected phase and/or a movie of whole heart cycles, rendered offscreen by the ray caster.
// Both commands build a RenderRequest and call renderScene(), so a setting means the same in
// both and a new one (layouts, views, annotations) is added in one place.
#pragma once

#include "ConsoleProgress.h"
#include "Options.h"

#include "fusion/Scene.h"
#include "io/output/OutputFile.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::app {

struct RenderRequest {
    ivec2 size{512, 512};
    bool pictures = true;             // one PNG per selected phase
    std::string phases = "all";       // parsePhases syntax: all, ed,es, 3, 0-9, 0,5,10-12
    std::string view;                 // standard anatomical view; empty = the scene's camera
    // The review workspace: a layout composed into one picture per phase (empty = the scene's
    // own), or views written one picture each into DIR/<view>/ (not both).
    std::string layout;               // 1, 1x2, 2x2, 1+3, plane, cardiac
    std::vector<std::string> views;   // 3d, plane:N, axial, coronal, sagittal, oblique, acquired
    bool annotations = true;          // burnt-in orientation marker, phase/time, ED/ES tag, legend
    std::optional<bool> jitter;       // overrides the scene's ray jitter when set
    // When set, phase k is rendered with jitter seed mix(jitterSeed, k): the same item and phase
    // always get the same seed, whichever process or order renders them.
    std::optional<std::uint32_t> jitterSeed;
    std::filesystem::path movie;      // empty = no movie; .mp4 or .avi
    double cycles = 1.0;
    double fps = 25.0;                // 0: one frame per acquired phase (MovieRequest::fps)
    io::Overwrite overwrite = io::Overwrite::No;
    std::size_t gpuBudgetBytes = 0;   // 0: what the driver reports free; sequences over it stream
};

// A request that cannot be drawn as asked (a layout and views together, views in a movie):
// throws UsageError with the reason.
void checkDrawable(const RenderRequest& request);

// Points the scene's camera at one of the six standard views (fusion::AnatomicalView), fitted to
// the scene's bounds; an empty name keeps the camera. Throws UsageError for an unknown name.
void applyStandardView(fusion::Scene& scene, const std::string& view);

// ED/ES as frames of the reference sequence: the frames shown at the scene's events
// (fusion::cardiacEventPhases: the scene's playback phases, the data's frames such as ACDC
// Info.cfg, end-diastole at the R wave of DICOM trigger times), -1 where none is known.
KeyFrames keyFrames(const fusion::Scene& scene);
std::vector<std::size_t> selectPhases(const fusion::Scene& scene, const std::string& phases);

// The picture of phase (frame) k of the reference modality.
std::filesystem::path phasePictureName(std::size_t frame);

class ProgressiveLoad;

struct RenderResult {
    std::vector<std::filesystem::path> written;  // pictures, then the movie (or its PNG folder)
    std::size_t uploadedFrames = 0;
    double gpuMiB = 0.0;
    double uploadSeconds = 0.0;
    double renderSeconds = 0.0;
    bool moviePngSequence = false;
    std::size_t movieFrames = 0;
    double movieFps = 0.0;
    // A progressive load: seconds from the start of renderScene to the first phase's frames
    // on the GPU, to its picture written, and to every frame resident.
    double firstFrameResidentSeconds = 0.0;
    double firstPictureSeconds = 0.0;
    double allResidentSeconds = 0.0;
};

// Renders what the request asks into outDir (pictures) and request.movie. A headless GL 4.5
// context must be current. Existing targets are refused before any GPU work unless the request
// overwrites. Throws UsageError, io::InputError, render::ContextError / ShaderError.
// `arriving` (a scene from ProgressiveLoad::firstScene()): the frames still being read are
// uploaded as they come, each phase is rendered as soon as its frames are in (phase 0 first,
// while the others inflate), and the host copy of each uploaded frame is dropped, frame 0's too
// once the slice views' automatic window is taken from it (nothing else in a render reads it
// again), so that host memory holds about one copy of the data. A sequence that streams (over
// the GPU budget) streams while it arrives and keeps every host frame (the ring reads them).
RenderResult renderScene(const fusion::Scene& scene, const RenderRequest& request, const std::filesystem::path& outDir,
                         ConsoleProgress& progress, ProgressiveLoad* arriving = nullptr);

}  // namespace phasecast::app
