// What a view's annotations say, as plain data: orientation (the view's screen axes in the
// LPS world), cardiac phase and time with each modality's current frame, the ED/ES tag, the
// scale of a slice view, a legend of the layers and the landmark markers. AnnotationContent.h fills it from a scene;
// a slice view fills its own (screen axes of the slice, mm per pixel).
#pragma once

#include "fusion/CardiacEvents.h"
#include "fusion/LandmarkMarkers.h"
#include "fusion/Math.h"
#include "fusion/MeasurementViews.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::annotations {

struct ModalityFrame {
    std::string name;
    std::size_t frame = 0;  // 0-based; shown 1-based ("frame 8 / 30"), as ACDC Info.cfg counts
    std::size_t frameCount = 1;
    // The file did not give this frame (a 4D file cut short): nothing is drawn for the layer,
    // and the line says so (fusion::missingFramesAt).
    bool missing = false;
};

struct LegendEntry {
    std::string name;       // the layer
    std::string colourMap;  // "transfer function", "grey", "hot", "cool", "colour"
    std::vector<std::array<std::uint8_t, 3>> ramp;  // swatch colours, low to high values
};

struct ViewAnnotations {
    // World (LPS, mm) directions of the view's screen right and screen up, and of the view
    // direction (into the screen): from the camera for a 3D view, from the slice for slices.
    dvec3 screenRight{1, 0, 0}, screenUp{0, 0, 1}, viewDirection{0, 1, 0};
    double phase = 0.0;      // cardiac phase in [0,1)
    double cycleMs = 1000.0; // one heart cycle (RR interval)
    // cycleMs is the reference clip's own length taken as one cycle: its file gives frame times
    // but nothing that says how long a beat is (fusion::VolumeSequence::cycleAssumed).
    bool cycleAssumed = false;
    std::vector<ModalityFrame> frames;
    // Every modality shown has one frame (a static volume, a single image): there is no phase
    // or time to tell, and no "phase 0 %" is drawn (issue 22).
    bool timeless = false;
    fusion::CardiacEvent event = fusion::CardiacEvent::None;
    std::optional<double> mmPerPixel;  // slice views: draws a scale bar
    std::vector<LegendEntry> legend;
    // The scene's landmark points seen in this view (fusion/LandmarkMarkers.h), at their pixels
    // in the view (rows top-down from the view's top-left corner).
    std::vector<fusion::LandmarkMarker> landmarks;
    // The scene's measurements seen in this view, at the phase shown (fusion/MeasurementViews.h).
    std::vector<fusion::MeasurementOverlay> measurements;
    // A layout's other views: the view's name ("axial", "plane: apical 4-chamber") in the
    // top-left box instead of the phase and frames; they carry no ED/ES tag and no legend, which
    // the layout's first view shows once for the whole picture.
    std::optional<std::string> title;
    // Where a slice or plane view's data lies: x, y, width, height in the view's own pixels (rows
    // top-down from its top-left corner), clipped to the view (sliceContentRect). A box of the
    // layout over it is drawn translucent, without its backdrop (AnnotationLayout::overContent).
    std::optional<glm::ivec4> content;
};

// Landmark marker colours: the reference (MR) point of a pair and the moving modality's (red and
// blue, apart from the slice views' crosshair and the first planes' intersection lines). A
// marker is a filled disc (a filled diamond for a target held out of the fit, a ring only for a
// pair placed at another phase) with a dark rim and its pair number beside it.
inline constexpr std::array<std::uint8_t, 3> ReferenceLandmarkColour{255, 70, 70};
inline constexpr std::array<std::uint8_t, 3> MovingLandmarkColour{70, 140, 255};
// The marker's radius in pixels for a view's annotation text size.
float landmarkMarkerRadius(float fontPixels);

// The orientation marker's axes: for each LPS axis, where its positive end points on screen
// (unit radius, y down as in pictures) and its letters. An axis seen end-on gets no letters.
struct MarkerAxis {
    dvec2 tip{0.0};
    const char* positive = "";  // "L", "P", "S"
    const char* negative = "";  // "R", "A", "I"
    double towardViewer = 0.0;  // > 0: the positive end points out of the screen
    bool labelled = true;
};
std::array<MarkerAxis, 3> orientationAxes(const ViewAnnotations& a);

// The marker's letters as drawn: one label at each labelled axis end, except that ends pointing
// within 35 degrees of each other share one label (an oblique view's "PS": mostly posterior, then
// superior), its letters in the order of their axes' projected lengths, at the longest one's tip.
struct MarkerLabel {
    dvec2 tip{0.0};  // the dominant end's tip (unit radius, y down)
    std::string text;
    int axis = 0;        // the dominant axis (0 x, 1 y, 2 z), for its colour
    bool positive = true;  // the dominant end is the axis's positive one
};
std::vector<MarkerLabel> markerLabels(const std::array<MarkerAxis, 3>& axes);

// The scale bar of a slice view: the longest of 1, 2, 5 x 10^k mm not over a fifth of the
// view's width, and its length in whole pixels.
struct ScaleBar {
    double mm = 0.0;
    int pixels = 0;
};
ScaleBar chooseScaleBar(double mmPerPixel, int viewWidthPixels);

}  // namespace phasecast::annotations
