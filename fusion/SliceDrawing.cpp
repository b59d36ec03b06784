#include "fusion/SliceDrawing.h"

#include "fusion/LandmarkMarkers.h"
#include "fusion/PerSequenceCache.h"
#include "fusion/VolumePadding.h"

#include <algorithm>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

double modeParameter(const LayerSliceStyle& s, double seconds) {
    switch (s.mode) {
    case OverlayMode::Checkerboard: return std::max(s.checkerMm, 0.1);
    case OverlayMode::Swipe: return std::clamp(s.swipe, 0.0, 1.0);
    case OverlayMode::Flicker: return flickerShowsLayer(seconds, s.flickerHz) ? 1.0 : 0.0;
    default: return 0.0;
    }
}

// The crosshair through the cursor's pixel, across the view, with a gap of 5 pixels around the
// cursor so that the anatomy under it stays visible.
void addCrosshair(std::vector<ColouredSegment>& lines, dvec2 c, ivec2 size) {
    const double gap = 5.0;
    const dvec2 s(size);
    if (c.x < 0.0 || c.y < 0.0 || c.x > s.x || c.y > s.y) return;
    for (const PixelSegment seg : {PixelSegment{{0.0, c.y}, {c.x - gap, c.y}}, PixelSegment{{c.x + gap, c.y}, {s.x, c.y}},
                                   PixelSegment{{c.x, 0.0}, {c.x, c.y - gap}}, PixelSegment{{c.x, c.y + gap}, {c.x, s.y}}})
        if (seg.b.x > seg.a.x || seg.b.y > seg.a.y) lines.push_back({seg, CrosshairColour});  // none for a cursor at the edge
}

}  // namespace

dvec3 planeLineColour(std::size_t planeLayer) {
    static const dvec3 colours[] = {{1.0, 0.6, 0.1}, {0.2, 0.8, 1.0}, {1.0, 0.3, 0.9}, {1.0, 1.0, 0.2},
                                    {0.5, 0.5, 1.0}, {1.0, 0.4, 0.4}, {0.6, 1.0, 0.8}, {0.9, 0.9, 0.9}};
    return colours[planeLayer % 8];
}

dvec2 automaticWindow(const std::shared_ptr<const VolumeSequence>& sequence) {
    static PerSequenceCache<dvec2> cache;
    if (std::optional<dvec2> kept = cache.find(sequence)) return *kept;
    // Frame 0; a sequence whose host copy of it has gone (apps/ProgressiveLoad: `render` takes
    // this window before it drops frame 0) falls back to the first frame still on the host.
    const auto onHost = std::find_if(sequence->frames.begin(), sequence->frames.end(), [](const FrameData& f) { return bool(f); });
    if (onHost == sequence->frames.end()) throw std::invalid_argument("the automatic window needs a frame on the host");
    const std::size_t frame = std::size_t(onHost - sequence->frames.begin());
    // A strided subset of at most ~1M voxels is enough for percentiles; a volume's padding (the
    // zeros around a 3D ultrasound sector) is left out, as the transfer function's window does.
    std::vector<double> values = signalSamples(*sequence, frame, std::size_t(1) << 20);
    if (values.empty()) values.push_back(0.0);
    const auto at = [&](double q) {
        auto k = values.begin() + std::ptrdiff_t(q * double(values.size() - 1));
        std::nth_element(values.begin(), k, values.end());
        return *k;
    };
    dvec2 w(at(0.01), at(0.99));
    if (!(w.y > w.x)) w = dvec2(sequence->valueRange().first, sequence->valueRange().second);
    if (!(w.y > w.x)) w.y = w.x + 1.0;
    cache.keep(sequence, w);
    return w;
}

SliceDrawing describeSlice(const Scene& scene, const SceneFrame& frame, const ViewState& view, ivec2 size,
                           double seconds) {
    const Workspace& ws = scene.workspace;
    const WorldCursor cursor = ws.cursor.value_or(centredCursor(scene));
    SliceDrawing d;
    d.geometry = sliceGeometry(scene, frame, view, cursor, size);
    d.background = scene.render.background;
    d.lineHalfWidth = std::max(0.5, std::min(size.x, size.y) / 512.0);
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
        const std::size_t layer = frame.volumes[i].layer;
        SliceVolume v;
        v.inFrame = i;
        v.style = volumeStyle(ws, layer);
        if (v.style.window > 0.0) {
            v.windowLo = v.style.level - 0.5 * v.style.window;
            v.windowHi = v.style.level + 0.5 * v.style.window;
        } else {
            const dvec2 w = automaticWindow(scene.volumes[layer].sequence);
            v.windowLo = w.x, v.windowHi = w.y;
        }
        v.modeParameter = modeParameter(v.style, seconds);
        d.volumes.push_back(v);
    }
    if (view.spec.kind == ViewKind::Plane) {
        for (std::size_t i = 0; i < frame.planes.size(); ++i)
            if (int(frame.planes[i].layer) == view.spec.plane) {
                SlicePlane p;
                p.inFrame = i;
                p.style = planeStyle(ws, frame.planes[i].layer);
                p.modeParameter = modeParameter(p.style, seconds);
                d.plane = p;
            }
    }
    // In a plane view the cursor is drawn only when it lies on the plane (within 1 mm). Later
    // lines go over earlier ones: plane intersections over the crosshair, which often runs
    // along them (planes through the cursor).
    if (ws.crosshair && (!d.plane || std::abs(d.geometry.distance(cursor.world)) <= 1.0))
        addCrosshair(d.lines, d.geometry.pixelAt(cursor.world), size);
    if (ws.intersectionLines)
        for (std::size_t i = 0; i < frame.planes.size(); ++i) {
            if (d.plane && d.plane->inFrame == i) continue;
            if (const auto seg = planeIntersection(frame, i, d.geometry))
                d.lines.push_back({*seg, planeLineColour(frame.planes[i].layer)});
        }
    if (d.lines.size() > MaxSliceLines) d.lines.resize(MaxSliceLines);
    return d;
}

std::vector<ColouredSegment> cursorMarker(const Camera& camera, ivec2 size, const WorldCursor& cursor, double halfLengthMm) {
    std::vector<ColouredSegment> lines;
    for (int axis = 0; axis < 3; ++axis) {
        dvec3 offset(0.0);
        offset[axis] = halfLengthMm;
        const auto a = projectToPicture(camera, size, cursor.world - offset), c = projectToPicture(camera, size, cursor.world + offset);
        if (a && c) lines.push_back({{*a, *c}, CrosshairColour});
    }
    return lines;
}

double distanceToSegment(dvec2 p, const PixelSegment& s) {
    const dvec2 ab = s.b - s.a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (s.a + t * ab));
}

}  // namespace phasecast::fusion
