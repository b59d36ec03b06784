// Finds the scan sector (the fan) of a 2D ultrasound cine from its pixels: the region that
// changes from frame to frame (tissue speckle and motion do; burnt-in text, rulers and logos do
// not), opened to drop thin lines such as the ECG trace, without specks, and the smallest sector
// (apex, two edges, near and far radii) that holds it. The smallest sector, not the region's
// outline: in a colour-Doppler echo the colour box varies most and is a small sector of its own
// inside the grey B-mode fan, whose still parts (blood, a dark band below the near field) leave
// the region's sides ragged; the B-mode tissue that does move reaches the fan's edges, its near
// field the apex and its deepest echoes the far arc. No GL, no file format.
#pragma once

#include "fusion/SimulatedUltrasound.h"

#include <optional>
#include <vector>

namespace phasecast::fusion {

struct PixelBox {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0
};

struct FanDetection {
    Sector sector;                     // apex in pixels, half angle, near/far radii in mm
    double tiltDegrees = 0.0;          // the fan's axis from the image's vertical (Sector assumes 0)
    std::vector<std::uint8_t> region;  // the pixels the fan was fitted to (one per pixel)
    PixelBox bounds;                   // their bounding box
};

struct FanDetectionOptions {
    // A pixel belongs to the scan where its gray value (mean of the colour channels) varies over
    // the frames by more than this share of the value range.
    double variationFraction = 0.02;
    int openingRadius = 2;   // pixels: removes lines up to 2 * radius wide
    PixelBox searchBox;      // only pixels inside it (e.g. the DICOM ultrasound region); empty: all
};

// Nothing when the sequence has fewer than 2 frames or no region that varies.
std::optional<FanDetection> detectFan(const VolumeSequence& images, const FanDetectionOptions& options = {});

}  // namespace phasecast::fusion
