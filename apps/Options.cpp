#include "Options.h"

#include "fusion/Layout.h"
#include "fusion/ViewSpec.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

namespace phasecast::app {

ivec2 parseSize(const std::string& text) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        throw UsageError("--size: expected WxH between 1x1 and 16384x16384, e.g. 1920x1080; got '" + text + "'");
    return {w, h};
}

namespace {
// One frame number of a --phases list (`text` is the whole list, for the message).
std::size_t phaseNumber(const std::string& s, const std::string& text) {
    std::size_t used = 0;
    long v = -1;
    try {
        v = std::stol(s, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != s.size() || v < 0)
        throw UsageError("--phases: expected 'all', 'ed', 'es', N, A-B or a comma list of them; got '" + text + "'");
    return std::size_t(v);
}
}  // namespace

void checkPhasesSyntax(const std::string& text) {
    if (text == "all") return;
    std::stringstream ss(text);
    std::string part;
    bool any = false;
    while (std::getline(ss, part, ',')) {
        any = true;
        if (part == "ed" || part == "ED" || part == "es" || part == "ES") continue;
        const auto dash = part.find('-');
        const std::size_t a = phaseNumber(part.substr(0, dash), text);
        if (dash != std::string::npos && phaseNumber(part.substr(dash + 1), text) < a)
            throw UsageError("--phases: range " + part + " runs backwards");
    }
    if (!any) throw UsageError("--phases: no phase selected");
}

std::vector<std::size_t> parsePhases(const std::string& text, std::size_t frameCount, KeyFrames keys) {
    std::set<std::size_t> out;
    if (text == "all") {
        for (std::size_t k = 0; k < frameCount; ++k) out.insert(k);
        return {out.begin(), out.end()};
    }
    std::stringstream ss(text);
    std::string part;
    const auto number = [&](const std::string& s) {
        const std::size_t v = phaseNumber(s, text);
        if (v >= frameCount)
            throw UsageError("--phases: frame " + std::to_string(v) + " does not exist (the sequence has " +
                             std::to_string(frameCount) + " frames, 0-" + std::to_string(frameCount - 1) + ")");
        return v;
    };
    const auto keyFrame = [&](int frame, const char* name, const char* what, const char* sources) {
        if (frame < 0 || std::size_t(frame) >= frameCount)
            throw UsageError(std::string("--phases ") + name + ": the sequence does not say which frame is " + what + " (" +
                             sources + "; in the viewer, E marks the frame shown as end-diastole and Shift+E as " +
                             "end-systole, and a session saved with Ctrl+S keeps them)");
        return std::size_t(frame);
    };
    while (std::getline(ss, part, ',')) {
        if (part == "ed" || part == "ED") {
            out.insert(keyFrame(keys.endDiastole, "ed", "end-diastole",
                                "the scene's playback \"endDiastolePhase\", an ACDC Info.cfg beside the file or the "
                                "trigger times of a gated DICOM series tell it"));
            continue;
        }
        if (part == "es" || part == "ES") {
            out.insert(keyFrame(keys.endSystole, "es", "end-systole",
                                "the scene's playback \"endSystolePhase\" or an ACDC Info.cfg beside the file tells it"));
            continue;
        }
        const auto dash = part.find('-');
        if (dash == std::string::npos) {
            out.insert(number(part));
        } else {
            const std::size_t a = number(part.substr(0, dash)), b = number(part.substr(dash + 1));
            if (b < a) throw UsageError("--phases: range " + part + " runs backwards");
            for (std::size_t k = a; k <= b; ++k) out.insert(k);
        }
    }
    if (out.empty()) throw UsageError("--phases: no phase selected");
    return {out.begin(), out.end()};
}

void checkLayoutNames(const std::string& layout, const std::vector<std::string>& views) {
    if (!layout.empty() && !fusion::parseLayout(layout))
        throw UsageError("layout: expected one of 1, 1x2, 2x2, 1+3, plane, cardiac; got '" + layout + "'");
    for (const auto& v : views)
        if (!fusion::ViewSpec::parse(v))
            throw UsageError("views: expected 3d, plane:N, axial, coronal, sagittal, oblique or acquired; got '" + v + "'");
}

}  // namespace phasecast::app
