#include "render/MarchVariant.h"

namespace phasecast::render {

const std::vector<MarchVariant::Switch>& MarchVariant::switches() {
    static const std::vector<Switch> all = {
        {"CROP_BOX", &MarchVariant::cropBox},       {"LAYER_CROP", &MarchVariant::layerCrop},
        {"OVERLAP_MAX", &MarchVariant::overlapMax}, {"JITTER", &MarchVariant::jitter},
        {"BINDLESS", &MarchVariant::bindless},      {"SKIP_EMPTY", &MarchVariant::skipEmpty},
        {"PAIRED_STEPS", &MarchVariant::pairedSteps}, {"COUNT_SAMPLES", &MarchVariant::countSamples},
    };
    return all;
}

std::vector<std::string> MarchVariant::defines() const {
    std::vector<std::string> d;
    d.push_back("NUM_VOLUMES " + std::to_string(volumes));
    d.push_back("NUM_PLANES " + std::to_string(planes));
    d.push_back("NUM_CLIP_PLANES " + std::to_string(clipPlanes));
    if (cropBox) d.push_back("CROP_BOX");
    d.push_back("LAYER_CLIP_PLANES " + std::to_string(layerClipPlanes));
    if (layerCrop) d.push_back("LAYER_CROP");
    if (shadingMask) d.push_back("SHADING_MASK " + std::to_string(shadingMask));
    if (projection == MarchProjection::Maximum) d.push_back("PROJECTION_MAX");
    if (projection == MarchProjection::Minimum) d.push_back("PROJECTION_MIN");
    if (volumeBlend | planeBlend) {
        d.push_back("TEMPORAL_BLEND");
        d.push_back("VOLUME_BLEND_MASK " + std::to_string(volumeBlend) + "u");
        d.push_back("PLANE_BLEND_MASK " + std::to_string(planeBlend) + "u");
    }
    if (overlapMax) d.push_back("OVERLAP_MAX");
    if (jitter) d.push_back("JITTER");
    if (bindless) d.push_back("BINDLESS");
    if (skipEmpty) d.push_back("SKIP_EMPTY");
    if (pairedSteps) d.push_back("PAIRED_STEPS");
    if (tile.x > 0 && tile.y > 0) {
        d.push_back("PC_TILE_X " + std::to_string(tile.x));
        d.push_back("PC_TILE_Y " + std::to_string(tile.y));
    }
    if (countSamples) d.push_back("COUNT_SAMPLES");
    return d;
}

std::string MarchVariant::key() const {
    std::string k;
    for (const std::string& d : defines()) k += d + ";";
    return k;
}

}  // namespace phasecast::render
