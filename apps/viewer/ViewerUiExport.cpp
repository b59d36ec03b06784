// The export and session panel: screenshot (the view's size or a chosen size, JSON sidecar), movie
// (cycles, fps, size; progress and cancel), save and open the session's scene file.
#include "viewer/ViewerState.h"

#include "SceneLoading.h"
#include "io/InputError.h"

#include <imgui.h>

namespace phasecast::app {

namespace {
io::Overwrite overwriteOf(const ViewerState& s) { return s.form.overwrite ? io::Overwrite::Yes : io::Overwrite::No; }

}  // namespace

void drawExportPanel(ViewerState& s) {
    ExportForm& f = s.form;
    ImGui::Checkbox("overwrite existing files", &f.overwrite);
    bool annotations = s.view->annotations();
    if (ImGui::Checkbox("annotations (A)", &annotations)) guarded(s, [&] { s.view->setAnnotations(annotations); });
    ImGui::Separator();
    ImGui::InputText("screenshot", f.screenshotFile, sizeof f.screenshotFile);
    ImGui::Checkbox("the view's size", &f.windowSize);
    if (!f.windowSize) ImGui::InputInt2("size (px)", f.size);
    if (ImGui::Button("Save screenshot + sidecar"))
        guarded(s, [&] {
            const ivec2 size = f.windowSize ? ivec2(0) : glm::clamp(ivec2(f.size[0], f.size[1]), ivec2(1), ivec2(16384));
            saveScreenshot(s, f.screenshotFile, size, overwriteOf(s));
        });

    ImGui::Separator();
    ImGui::InputText("movie (.mp4/.avi)", f.movieFile, sizeof f.movieFile);
    ImGui::DragFloat("cycles", &f.cycles, 0.1f, 0.1f, 100.0f, "%.1f");
    ImGui::Checkbox("one frame per acquired phase", &f.framePerPhase);
    if (!f.framePerPhase) ImGui::DragFloat("fps", &f.fps, 1.0f, 1.0f, 120.0f, "%.0f");
    ImGui::Checkbox("the view's size##movie", &f.movieViewSize);
    if (!f.movieViewSize) ImGui::InputInt2("movie size", f.movieSize);
    if (s.movie) {
        ImGui::ProgressBar(float(s.movie->progress()), ImVec2(-80, 0));
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            s.movie.reset();  // removes what was written
            s.report("movie export cancelled");
        }
    } else if (ImGui::Button("Export movie (M)")) {
        guarded(s, [&] {
            MovieRequest r;
            r.file = f.movieFile;
            r.cycles = f.cycles;
            r.fps = f.framePerPhase ? 0.0 : f.fps;
            r.size = f.movieViewSize ? movieSizeOfView(s) : glm::clamp(ivec2(f.movieSize[0], f.movieSize[1]), ivec2(2), ivec2(8192));
            r.overwrite = overwriteOf(s);
            startMovie(s, r);
        });
    }

    ImGui::Separator();
    ImGui::InputText("session", f.sessionFile, sizeof f.sessionFile);
    if (ImGui::Button("Save session (Ctrl+S)")) guarded(s, [&] { saveSession(s, f.sessionFile, overwriteOf(s)); });
    ImGui::InputText("open", f.openFile, sizeof f.openFile);
    if (ImGui::Button("Open scene or volume") && !s.loader) {
        const std::filesystem::path file = f.openFile;
        s.loader = SceneLoader::open(file);
    }
    ImGui::SameLine();
    if (ImGui::Button("Add to the scene") && !s.loader) guarded(s, [&] { addModality(s, f.openFile); });
}

}  // namespace phasecast::app
