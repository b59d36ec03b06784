#include "batch/ItemRunner.h"

#include "batch/BatchOutput.h"
#include "batch/DoneRecord.h"
#include "batch/ItemFolder.h"
#include "batch/RenderSlot.h"

#include "ConsoleProgress.h"
#include "RenderJob.h"
#include "SceneLoading.h"

#include "io/InputError.h"
#include "render/GlContext.h"

#include <chrono>
#include <functional>

namespace phasecast::app::batch {

namespace fs = std::filesystem;

fs::path partialDir(const fs::path& outDir) { return outDir / ".partial"; }

namespace {
// A stable 32-bit seed from the item's id (FNV-1a): the jitter of an item does not depend on
// its position in the cohort, its shard or the process that renders it.
std::uint32_t itemSeed(const std::string& id) {
    std::uint32_t h = 2166136261u;
    for (unsigned char c : id) h = (h ^ c) * 16777619u;
    return h;
}

RenderRequest requestFor(const CohortItem& item, const fs::path& staging) {
    RenderRequest r;
    r.size = item.size;
    r.pictures = item.pictures();
    r.phases = item.phases;
    r.view = item.view;
    r.layout = item.layout;
    r.views = item.views;
    r.annotations = item.annotations;
    r.jitter = item.jitter;
    r.jitterSeed = itemSeed(item.id);
    if (item.movie) {
        r.movie = staging / ("movie." + item.movie->format);
        r.cycles = item.movie->cycles;
        r.fps = item.movie->fps;
    }
    return r;
}

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void renderInto(const CohortItem& item, const fs::path& outDir, const fs::path& staging) {
    const RenderRequest request = requestFor(item, staging);
    checkDrawable(request);  // refuse what this build cannot draw before reading anything
    const auto started = std::chrono::steady_clock::now();
    fusion::Scene scene = loadScene(item.input);
    // A scene's sources too must lie outside what batch writes, before anything is rendered.
    std::vector<fs::path> read;
    for (const FileStamp& s : inputStamps(item, scene)) read.push_back(s.path);
    checkInputsOutsideOutputs(item, read, outDir);
    applyStandardView(scene, request.view);
    if (request.pictures) selectPhases(scene, request.phases);  // an unknown ed/es fails before the GPU wait
    RenderProvenance provenance;
    provenance.loadSeconds = since(started);

    // Loading overlaps another item's rendering; the GPU work waits for a render slot.
    const RenderSlot slot = RenderSlot::acquire();
    auto context = render::HeadlessContext::create();
    provenance.renderer = render::glRendererString();
    provenance.glVersion = render::glVersionString();
    provenance.context = context->description();
    ConsoleProgress quiet(false);
    const RenderResult result = renderScene(scene, request, staging, quiet);
    provenance.uploadSeconds = result.uploadSeconds;
    provenance.renderSeconds = result.renderSeconds;

    writeJsonFile(staging / "done.json", makeDoneRecord(item, inputStamps(item, scene), staging, provenance));
}
}  // namespace

int runItem(const CohortItem& item, const fs::path& outDir, bool overwrite) {
    // Refusals first, before anything is written: an input inside the outputs, a folder not ours.
    checkInputsOutsideOutputs(item, {item.input}, outDir);
    checkItemFolder(item, outDir, overwrite);
    const fs::path staging = partialDir(outDir) / item.id;
    std::error_code ec;
    fs::remove_all(staging, ec);  // what a killed run of this item left
    fs::create_directories(staging, ec);
    if (!fs::is_directory(staging)) throw io::InputError(staging, "--out", "cannot create the item's folder: " + ec.message());
    try {
        renderInto(item, outDir, staging);
        publishItem(staging, outDir / item.id, item.id, overwrite);
    } catch (...) {
        fs::remove_all(staging, ec);  // a failed item leaves nothing half-made
        throw;
    }
    fs::remove(partialDir(outDir), ec);  // only when empty
    return 0;
}

}  // namespace phasecast::app::batch
