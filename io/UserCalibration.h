// What the user gives an ultrasound plane whose file carries no pixel scale or no cardiac timing
// (issue 11): a pixel size in mm (or the image depth, rows x mm per pixel), and R-peak frames
// marked on the timeline. The marked R peaks place the cine in the cycle as the DICOM R Wave
// Time Vector does (io/FramePhases phasesFromRPeaks, the frames taken as evenly spaced in time):
// phase 0 at each R peak, linear to the next; before the first and after the last peak the
// nearest R-R interval extends, and with one peak the cine is one cycle from it. The R peak is
// end-diastole: it lands on the MR's end-diastole phase. Frames of several beats are kept; one
// beat, from one marked R peak to the next, plays.
#pragma once

#include "fusion/Scene.h"

#include <string>
#include <vector>

namespace phasecast::io {

// The phase of every frame of an n-frame cine by its R-peak frames, shifted so that R falls on
// `endDiastolePhase`. Empty without peaks. Throws std::invalid_argument unless the frames are
// strictly ascending and within [0, n).
std::vector<double> markedRPeakPhases(int frameCount, const std::vector<int>& rPeakFrames, double endDiastolePhase = 0.0);

// How many beats can play: one with a single peak (the whole cine), else one per pair of
// neighbouring peaks; 0 without peaks.
int markedBeatCount(int frameCount, const std::vector<int>& rPeakFrames);

// The frames of beat `beat` (0-based): every frame with a single peak, else the frames from peak
// `beat` up to (not including) peak `beat + 1`. Throws std::invalid_argument for a beat that is
// not there.
std::vector<std::size_t> markedBeatFrames(int frameCount, const std::vector<int>& rPeakFrames, int beat);

// The image depth (rows x mm per pixel) a plane without any pixel size is shown at: 160 mm, a
// typical adult transthoracic depth (parasternal views are imaged at about 12-16 cm, apical ones
// at 14-18 cm: the ASE's guidelines for a comprehensive transthoracic examination, Mitchell et
// al., J Am Soc Echocardiogr 2019;32:1-64). A guess that keeps the picture heart-sized, said as a
// warning until the user enters the scale; 1 mm per pixel made a 600 x 430 echo 600 mm wide.
inline constexpr double kAssumedImageDepthMm = 160.0;
// Square pixels of kAssumedImageDepthMm over `rows`.
inline double assumedMmPerPixel(int rows) { return kAssumedImageDepthMm / double(rows > 0 ? rows : 1); }

// Makes layer.images from the images as read (layer.sourceImages; the first time, layer.images)
// and layer.calibration: square pixels of calibration.mmPerPixel (without one, for images with no
// scale of their own and no tracking, of assumedMmPerPixel), and the frames of the chosen
// beat with their R-peak phases. With nothing to apply the images are the ones read. The frame
// data is shared, not copied. Throws std::invalid_argument for marks that do not fit the images
// (a frame past the end, a beat not there, per-frame poses, a non-positive scale) and for a
// pixel size on a tracked plane (PLUS keeps the scale in its transforms).
void applyPlaneCalibration(fusion::PlaneLayer& layer, double endDiastolePhase = 0.0);

// The images as read: layer.sourceImages when the calibration made layer.images, else layer.images.
const fusion::VolumeSequence* imagesAsRead(const fusion::PlaneLayer& layer);

// Where the plane's pixel scale comes from, for the viewer and `info`: the user's value, the
// PLUS calibration, the file, or a warning that there is none and the assumed depth is shown.
std::string pixelScaleNote(const fusion::PlaneLayer& layer);
// True when the plane is drawn at the assumed depth for want of a scale.
bool lacksPixelScale(const fusion::PlaneLayer& layer);
// The warning (pixelScaleNote) of every plane drawn at the assumed depth for want of a scale, in
// plane order: none for a plane whose scale is known (the file's, PLUS's, the user's). The
// readers only note where a scale came from (ReadReport::notes); the commands and the viewer
// say this once the scene is read and its calibration applied.
std::vector<std::string> pixelScaleWarnings(const fusion::Scene& scene);

}  // namespace phasecast::io
