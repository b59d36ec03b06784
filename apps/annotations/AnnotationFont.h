// The annotation font: DejaVu Sans, embedded in the binary at build time, rasterized by Dear
// ImGui (stb_truetype) into one atlas at a few pixel sizes, so that text is drawn at its own
// size and never scaled.
#pragma once

#include <imgui.h>

#include <memory>
#include <vector>

namespace phasecast::annotations {

class AnnotationFonts {
public:
    AnnotationFonts();  // rasterizes the atlas (CPU only, no GL)
    ~AnnotationFonts();
    AnnotationFonts(const AnnotationFonts&) = delete;
    AnnotationFonts& operator=(const AnnotationFonts&) = delete;

    // The largest rasterized size not above `pixels` (the smallest one below that).
    ImFont* font(float pixels) const;
    ImFontAtlas* atlas() const { return atlas_.get(); }

private:
    std::unique_ptr<ImFontAtlas> atlas_;
    std::vector<ImFont*> fonts_;  // ascending size
};

}  // namespace phasecast::annotations
