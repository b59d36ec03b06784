#include "io/igtl/LiveMessage.h"

#include <chrono>

namespace phasecast::io {

dvec3 imageCentreIndex(const ivec3& dims) {
    if (dims.z == 1) return {dims.x / 2.0, dims.y / 2.0, 0.0};
    return (dvec3(dims) - 1.0) / 2.0;
}

dmat4 frameFromIndexOf(const dmat4& messageMatrix, const dvec3& spacing, const ivec3& dims) {
    dmat4 scale(1.0);
    for (int a = 0; a < 3; ++a) scale[a][a] = spacing[a];
    dmat4 fromCentre(1.0);
    fromCentre[3] = dvec4(-imageCentreIndex(dims), 1.0);
    return messageMatrix * scale * fromCentre;
}

void messageMatrixOf(const dmat4& frameFromIndex, const ivec3& dims, dmat4& messageMatrix, dvec3& spacing) {
    messageMatrix = dmat4(1.0);
    for (int a = 0; a < 3; ++a) {
        const dvec3 axis(frameFromIndex[a]);
        spacing[a] = glm::length(axis);
        messageMatrix[a] = dvec4(spacing[a] > 0.0 ? axis / spacing[a] : dvec3(0.0), 0.0);
    }
    messageMatrix[3] = frameFromIndex * dvec4(imageCentreIndex(dims), 1.0);
}

double liveClockSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace phasecast::io
