#include "annotations/AnnotationLayout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phasecast::annotations {

std::array<MarkerAxis, 3> orientationAxes(const ViewAnnotations& a) {
    const dvec3 right = glm::normalize(a.screenRight), up = glm::normalize(a.screenUp);
    const dvec3 toward = -glm::normalize(a.viewDirection);
    // LPS: +x is the patient's left, +y posterior, +z superior.
    const dvec3 dirs[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const char* positive[3] = {"L", "P", "S"};
    const char* negative[3] = {"R", "A", "I"};
    std::array<MarkerAxis, 3> axes;
    for (int i = 0; i < 3; ++i) {
        MarkerAxis& m = axes[i];
        m.tip = {glm::dot(dirs[i], right), -glm::dot(dirs[i], up)};
        m.positive = positive[i];
        m.negative = negative[i];
        m.towardViewer = glm::dot(dirs[i], toward);
        // Seen nearly end-on, both letters would sit on the centre: name only the axes that lie
        // in the picture (projected length at least 0.3 of the radius, about 73 degrees off it).
        m.labelled = glm::length(m.tip) >= 0.3;
    }
    return axes;
}

std::vector<MarkerLabel> markerLabels(const std::array<MarkerAxis, 3>& axes) {
    struct End {
        MarkerLabel label;
        double length;
    };
    std::vector<End> ends;
    for (int i = 0; i < 3; ++i) {
        const MarkerAxis& m = axes[std::size_t(i)];
        if (!m.labelled) continue;
        const double length = glm::length(m.tip);
        ends.push_back({{m.tip, m.positive, i, true}, length});
        ends.push_back({{-m.tip, m.negative, i, false}, length});
    }
    std::stable_sort(ends.begin(), ends.end(), [](const End& a, const End& b) { return a.length > b.length; });
    const double together = std::cos(glm::radians(35.0));
    std::vector<MarkerLabel> labels;
    for (const End& e : ends) {
        auto near = std::find_if(labels.begin(), labels.end(), [&](const MarkerLabel& l) {
            return glm::dot(glm::normalize(l.tip), glm::normalize(e.label.tip)) > together;
        });
        if (near == labels.end()) labels.push_back(e.label);
        else near->text += e.label.text;
    }
    return labels;
}

ScaleBar chooseScaleBar(double mmPerPixel, int viewWidthPixels) {
    ScaleBar bar;
    if (!(mmPerPixel > 0.0) || !std::isfinite(mmPerPixel) || viewWidthPixels <= 0) return bar;
    const double maxMm = 0.2 * viewWidthPixels * mmPerPixel;
    double best = 0.0;
    for (int e = -3; e <= 6; ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            const double mm = m * std::pow(10.0, e);
            if (mm <= maxMm) best = std::max(best, mm);
        }
    if (best <= 0.0) return bar;
    bar.mm = best;
    bar.pixels = int(std::lround(best / mmPerPixel));
    return bar;
}

std::string scaleBarLabel(const ScaleBar& bar) {
    char text[32];
    std::snprintf(text, sizeof text, bar.mm >= 1.0 ? "%.0f mm" : "%.3g mm", bar.mm);
    return text;
}

float annotationFontPixels(int viewHeight) { return std::clamp(std::round(float(viewHeight) / 36.0f), 12.0f, 32.0f); }

namespace {
// A whole number for the label, halves rounded up with a tolerance of a few ulps: a phase of
// 5/8 reached through a frame time (0.625000001) or exactly (0.625) must read "63 %" alike,
// where printf's round-half-even would give 63 and 62.
long shown(double value) { return long(std::floor(value + 0.5 + 1e-9 * std::max(1.0, std::abs(value)))); }

std::string percent(double phase) { return "phase " + std::to_string(shown(100.0 * phase)) + " %"; }

std::vector<std::string> timingLines(const ViewAnnotations& a, bool compact) {
    if (a.title) return {*a.title};
    if (a.timeless) return {};  // one frame: no phase, no time, no "frame 1 / 1"
    char line[160];
    std::vector<std::string> lines;
    // Small views: the phase and time only, so that the line fits beside the tag.
    if (compact) std::snprintf(line, sizeof line, "%ld %%  \xC2\xB7  %ld ms", shown(100.0 * a.phase), shown(a.phase * a.cycleMs));
    else std::snprintf(line, sizeof line, "%s  \xC2\xB7  %ld ms of %ld ms", percent(a.phase).c_str(), shown(a.phase * a.cycleMs), shown(a.cycleMs));
    lines.push_back(line);
    // A frame the file did not give is said even in a small view: its layer is not drawn.
    for (const ModalityFrame& f : a.frames)
        if (f.missing) {
            if (compact) std::snprintf(line, sizeof line, "frame %zu/%zu not in file", f.frame + 1, f.frameCount);
            else std::snprintf(line, sizeof line, "%.28s  frame %zu / %zu not in the file", f.name.c_str(), f.frame + 1, f.frameCount);
            lines.push_back(line);
        }
    if (compact) return lines;
    if (a.cycleAssumed) lines.push_back("clip taken as one cycle");
    const std::size_t shown = std::min<std::size_t>(a.frames.size(), 5);
    for (std::size_t i = 0; i < shown; ++i) {
        const ModalityFrame& f = a.frames[i];
        if (f.missing) continue;
        std::snprintf(line, sizeof line, "%.28s  frame %zu / %zu", f.name.c_str(), f.frame + 1, f.frameCount);
        lines.push_back(line);
    }
    if (a.frames.size() > shown) lines.push_back("+ " + std::to_string(a.frames.size() - shown) + " more modalities");
    return lines;
}

float textWidth(const ImFont* font, const std::string& text) {
    return font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text.c_str()).x;
}

// `text` cut to fit `width` pixels, ending in "..." when cut (whole UTF-8 characters only).
std::string fitted(const ImFont* font, std::string text, float width) {
    if (textWidth(font, text) <= width) return text;
    const auto continuation = [](char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; };
    while (!text.empty()) {
        while (!text.empty() && continuation(text.back())) text.pop_back();
        if (!text.empty()) text.pop_back();  // the character's lead byte, or an ASCII letter
        if (textWidth(font, text + "...") <= width) return text + "...";
    }
    return "";
}
}  // namespace

AnnotationLayout layoutAnnotations(const AnnotationFonts& fonts, ivec2 targetSize, render::ViewRect rect,
                                   const ViewAnnotations& a) {
    AnnotationLayout l;
    l.view = {rect.origin.x, targetSize.y - rect.origin.y - rect.size.y, rect.size.x, rect.size.y};
    l.fontPixels = annotationFontPixels(rect.size.y);
    const ImFont* font = fonts.font(l.fontPixels);
    const ImFont* big = fonts.font(l.fontPixels * 1.5f);
    const float f = font->FontSize;
    // Compact below 150 px of height: a 2x2 layout at 640x400 (views of 319x199) keeps its
    // frames and its legend (issue 22), which fit there at the 12 px text.
    l.compact = rect.size.x < 240 || rect.size.y < 150;
    const int pad = int(std::lround(0.4f * f)), line = int(std::lround(font->FontSize * 1.2f));
    const Box& v = l.view;

    const int tagW = int(std::ceil(std::max(textWidth(big, "ED"), textWidth(big, "ES")))) + 2 * pad;
    const int tagH = int(std::lround(big->FontSize * 1.2f)) + 2 * pad;
    l.tag = {v.x + v.w - pad - tagW, v.y + pad, tagW, tagH};

    const int maxW = l.tag.x - v.x - 2 * pad;  // never under the tag
    l.timingLines = timingLines(a, l.compact);
    float widest = 0;
    for (std::string& s : l.timingLines) {
        s = fitted(font, s, float(maxW - 2 * pad));
        widest = std::max(widest, textWidth(font, s));
    }
    if (!l.timingLines.empty())
        l.timing = {v.x + pad, v.y + pad, std::max(0, std::min(int(std::ceil(widest)) + 2 * pad, maxW)),
                    int(l.timingLines.size()) * line + 2 * pad};

    if (a.content) {
        const glm::ivec4 c = *a.content;
        l.content = {v.x + c.x, v.y + c.y, c.z, c.w};
    }
    // Over a slice's data the small marker: it is drawn there without its disc.
    const Box fullMarker{v.x + v.w - pad - int(std::lround(5.5f * f)), v.y + v.h - pad - int(std::lround(5.5f * f)),
                         int(std::lround(5.5f * f)), int(std::lround(5.5f * f))};
    const int markerSide = int(std::lround((l.compact || l.overContent(fullMarker) ? 4.0f : 5.5f) * f));
    l.marker = {v.x + v.w - pad - markerSide, v.y + v.h - pad - markerSide, markerSide, markerSide};

    int left = v.x + pad;  // the legend's right edge is whatever the bar and marker leave
    int right = l.marker.x - pad;
    if (a.mmPerPixel) {
        l.bar = chooseScaleBar(*a.mmPerPixel, v.w);
        if (l.bar.pixels > 0) {
            // As wide as the bar or its label, whichever is wider: a 20 mm bar of 14 pixels in a
            // small view cut its "20 mm" to "0 mm".
            const int labelW = int(std::ceil(textWidth(font, scaleBarLabel(l.bar))));
            const int w = std::max(l.bar.pixels, labelW) + 2 * pad;
            const int h = line + std::max(2, int(f / 5)) + 3 * pad;
            l.scaleBar = {right - w, v.y + v.h - pad - h, w, h};
            right = l.scaleBar.x - pad;
        }
    }
    if (!l.compact && !a.legend.empty() && v.h > 0) {
        // At most 6 rows, and no more than fit under the timing box.
        const int room = v.y + v.h - pad - (l.timing.empty() ? v.y : l.timing.y + l.timing.h) - pad - 2 * pad;
        const std::size_t rows = std::min<std::size_t>({a.legend.size(), 6, std::size_t(std::max(0, room / line))});
        if (rows == 0) return l;
        float legendW = 0;
        for (std::size_t i = 0; i < rows; ++i)
            legendW = std::max(legendW, 3.5f * f + textWidth(font, a.legend[i].name + "  " + a.legend[i].colourMap));
        const int h = int(rows) * line + 2 * pad;
        l.legend = {left, v.y + v.h - pad - h, std::max(0, std::min(int(std::ceil(legendW)) + 2 * pad, right - left)), h};
        // Names that do not fit the box end in "...", never cut mid-letter by the box's edge.
        const float textRoom = float(l.legend.w - 2 * pad) - 3.5f * f;
        for (std::size_t i = 0; i < rows; ++i)
            l.legendLines.push_back(fitted(font, a.legend[i].name + "  " + a.legend[i].colourMap, textRoom));
    }
    return l;
}

}  // namespace phasecast::annotations
