#include "fusion/EchoModel.h"

#include <algorithm>

namespace phasecast::fusion {

double EchoModel::brightness(double x) const {
    if (points.empty()) return x;
    if (x <= points.front().x) return points.front().y;
    if (x >= points.back().x) return points.back().y;
    const auto it = std::upper_bound(points.begin(), points.end(), x, [](double v, const dvec2& p) { return v < p.x; });
    const dvec2 a = *(it - 1), b = *it;
    return b.x > a.x ? glm::mix(a.y, b.y, (x - a.x) / (b.x - a.x)) : b.y;
}

}  // namespace phasecast::fusion
