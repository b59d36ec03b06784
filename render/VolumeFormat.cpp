#include "render/VolumeFormat.h"

#include <stdexcept>

namespace phasecast::render {

VolumeTextureFormat volumeTextureFormat(fusion::ScalarType type) {
    using fusion::ScalarType;
    switch (type) {
    case ScalarType::UInt8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE};
    case ScalarType::Int8: return {GL_R8_SNORM, GL_RED, GL_BYTE};
    case ScalarType::UInt16: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT};
    case ScalarType::Int16: return {GL_R16_SNORM, GL_RED, GL_SHORT};
    case ScalarType::Float32: return {GL_R32F, GL_RED, GL_FLOAT};
    }
    throw std::invalid_argument("unknown scalar type");
}

}  // namespace phasecast::render
