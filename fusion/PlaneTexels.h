// The texels of one 2D ultrasound frame, as the GPU and the CPU reference both read them. Gray
// frames keep their full bit depth: two 16-bit channels (an RG16 texture), the value range mapped
// onto 0..65535 and the scan-sector mask beside it (65535 in the fan, 0 outside). Colour frames
// are RGBA8, their RGB kept and alpha the mask. The mask makes the rectangle around the fan
// transparent rather than black.
#pragma once

#include "fusion/Scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace phasecast::fusion {

struct PlaneTexels {
    bool colour = false;                 // RGBA8 in `rgba`; else RG16 (value, mask) in `valueMask`
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    std::vector<std::uint16_t> valueMask;
    // Whether pixel (x, y) is part of the scan.
    bool inSector(int x, int y) const {
        const std::size_t i = std::size_t(y) * width + x;
        return colour ? rgba[i * 4 + 3] != 0 : valueMask[i * 2 + 1] != 0;
    }
};

PlaneTexels planeTexels(const VolumeSequence& images, std::size_t frame, SectorMode sector, const Sector& fan = {});
// Identifies the texels a layer's frames become (its images and sector settings): layers that
// share it share their resident textures. Compared exactly, field by field: any change of the
// fan, however small, makes other texels.
struct PlaneTexelKey {
    const VolumeSequence* images = nullptr;
    SectorMode sector = SectorMode::NonZero;
    Sector fan;  // the layer's when sector == SectorMode::Fan, else the default
    bool operator==(const PlaneTexelKey&) const = default;
};
PlaneTexelKey planeTexelKey(const PlaneLayer& layer);

// Window/level of a plane as scale and offset on its normalized gray value g in [0,1]:
// displayed = g * scale + offset.
dvec2 planeWindowTransform(const PlaneLayer& layer);

// The matrix taking world points to plane coordinates: (u, v) in [0,1] across the frame, w the
// signed distance from the plane in mm.
dmat4 planeFromWorld(const dmat4& worldFromTexture);

}  // namespace phasecast::fusion
