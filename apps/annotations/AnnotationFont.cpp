#include "annotations/AnnotationFont.h"

#include <stdexcept>

// The font file's bytes, linked in by the assembler (GNU as and clang's integrated one);
// CMake names the file and makes this object depend on it.
__asm__(".section .rodata\n"
        ".balign 16\n"
        ".global phasecastAnnotationFont\n"
        "phasecastAnnotationFont:\n"
        ".incbin \"" PHASECAST_ANNOTATION_FONT_FILE "\"\n"
        ".global phasecastAnnotationFontEnd\n"
        "phasecastAnnotationFontEnd:\n"
        ".previous\n");
extern "C" const unsigned char phasecastAnnotationFont[];
extern "C" const unsigned char phasecastAnnotationFontEnd[];

namespace phasecast::annotations {

namespace {
// Pixel sizes rasterized: annotations pick one from the picture's height (12 px at small
// sizes, 32 px at 1080 lines and above).
constexpr float Sizes[] = {12, 14, 16, 19, 22, 25, 28, 32};
}  // namespace

AnnotationFonts::AnnotationFonts() : atlas_(std::make_unique<ImFontAtlas>()) {
    const int bytes = int(phasecastAnnotationFontEnd - phasecastAnnotationFont);
    for (float size : Sizes) {
        ImFontConfig config;
        config.FontDataOwnedByAtlas = false;  // the bytes live in the binary
        config.OversampleH = 2;
        config.PixelSnapH = true;
        // ImGui's API takes a non-const pointer but only reads it when not owning the data.
        ImFont* f = atlas_->AddFontFromMemoryTTF(const_cast<unsigned char*>(phasecastAnnotationFont), bytes, size, &config,
                                                 atlas_->GetGlyphRangesDefault());
        if (!f) throw std::runtime_error("annotations: the embedded font could not be read");
        fonts_.push_back(f);
    }
    if (!atlas_->Build()) throw std::runtime_error("annotations: the font atlas could not be built");
}

AnnotationFonts::~AnnotationFonts() = default;

ImFont* AnnotationFonts::font(float pixels) const {
    ImFont* best = fonts_.front();
    for (ImFont* f : fonts_)
        if (f->FontSize <= pixels) best = f;
    return best;
}

}  // namespace phasecast::annotations
