// The RGBA8 texels of one 2D ultrasound frame, as the GPU and the CPU reference both read
// them: gray frames map the sequence's value range onto 0..255 (R = G = B), colour frames keep
// their RGB, and alpha is the scan-sector mask (255 in the fan, 0 outside), so that the
// rectangle around the fan is transparent rather than black.
#pragma once

#include "fusion/Scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace phasecast::fusion {

std::vector<std::uint8_t> planeTexels(const VolumeSequence& images, std::size_t frame, SectorMode sector,
                                      const Sector& fan = {});
// Identifies the texels a layer's frames become (its images and sector settings): layers that
// share it share their resident textures.
std::string planeTexelKey(const PlaneLayer& layer);

// Window/level of a plane as scale and offset on its normalized gray value g in [0,1]:
// displayed = g * scale + offset.
dvec2 planeWindowTransform(const PlaneLayer& layer);

// The matrix taking world points to plane coordinates: (u, v) in [0,1] across the frame, w the
// signed distance from the plane in mm.
dmat4 planeFromWorld(const dmat4& worldFromTexture);

}  // namespace phasecast::fusion
