#include "fusion/Landmarks.h"

#include "fusion/SymmetricEigen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

dvec3 centroid(const std::vector<dvec3>& points) {
    dvec3 sum(0.0);
    for (const dvec3& p : points) sum += p;
    return sum / double(points.size());
}

void checkPairs(const LandmarkPairs& pairs) {
    if (pairs.a.size() != pairs.b.size())
        throw std::invalid_argument("landmarks: " + std::to_string(pairs.a.size()) + " points in A but " +
                                    std::to_string(pairs.b.size()) + " in B");
    if (pairs.a.size() < 3)
        throw std::invalid_argument("landmarks: at least 3 pairs are needed, got " + std::to_string(pairs.a.size()));
    for (std::size_t i = 0; i < pairs.a.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(pairs.a[i][c]) || !std::isfinite(pairs.b[i][c]))
                throw std::invalid_argument("landmarks: pair " + std::to_string(i) + " is not finite");
}

// Rejects points on (or near) one line: the second principal extent must be a fair fraction of
// the first, else the rotation about the line is noise.
void checkSpread(const std::vector<dvec3>& points, const dvec3& centre, const char* which) {
    std::array<std::array<double, 3>, 3> cov{};
    for (const dvec3& p : points) {
        const dvec3 d = p - centre;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) cov[r][c] += d[r] * d[c];
    }
    const SymmetricEigen<3> e = symmetricEigen<3>(cov);
    if (!(e.values[0] > 0.0) || e.values[1] < 1e-6 * e.values[0])
        throw std::invalid_argument(std::string("landmarks: the points in ") + which +
                                    " are collinear or coincide; pick at least 3 points not on one line");
}

}  // namespace

LandmarkFitResult fitLandmarks(const LandmarkPairs& pairs, LandmarkFit fit) {
    checkPairs(pairs);
    const dvec3 ca = centroid(pairs.a), cb = centroid(pairs.b);
    checkSpread(pairs.a, ca, "A");
    checkSpread(pairs.b, cb, "B");

    // Horn (1987): with S = sum (b_i - cb)(a_i - ca)^T, the rotation taking B onto A is the unit
    // quaternion of the largest eigenvalue of the symmetric 4x4 matrix N built from S.
    double s[3][3] = {};
    double sumB2 = 0.0;
    for (std::size_t i = 0; i < pairs.a.size(); ++i) {
        const dvec3 da = pairs.a[i] - ca, db = pairs.b[i] - cb;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) s[r][c] += db[r] * da[c];
        sumB2 += glm::dot(db, db);
    }
    const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2];
    const double syx = s[1][0], syy = s[1][1], syz = s[1][2];
    const double szx = s[2][0], szy = s[2][1], szz = s[2][2];
    const std::array<std::array<double, 4>, 4> n{{
        {sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
        {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
        {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
        {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz},
    }};
    const SymmetricEigen<4> e = symmetricEigen<4>(n);
    const auto& q = e.vectors[0];  // (w, x, y, z)
    const dmat3 rotation = glm::mat3_cast(glm::normalize(glm::dquat(q[0], q[1], q[2], q[3])));

    LandmarkFitResult out;
    // The largest eigenvalue equals sum (a_i - ca) . R (b_i - cb): Umeyama's optimal scale is
    // that over the spread of B.
    out.scale = fit == LandmarkFit::Similarity ? e.values[0] / sumB2 : 1.0;
    out.aFromB = dmat4(rotation * out.scale);
    out.aFromB[3] = dvec4(ca - out.scale * (rotation * cb), 1.0);

    double sum2 = 0.0;
    for (std::size_t i = 0; i < pairs.a.size(); ++i) {
        const double d = glm::length(pairs.a[i] - transformPoint(out.aFromB, pairs.b[i]));
        out.residualsMm.push_back(d);
        sum2 += d * d;
    }
    out.freMm = std::sqrt(sum2 / double(pairs.a.size()));
    return out;
}

double registrationErrorMm(const dmat4& aFromB, const LandmarkPairs& pairs) {
    if (pairs.a.size() != pairs.b.size() || pairs.a.empty())
        throw std::invalid_argument("landmarks: equal, non-zero numbers of points expected in A and B");
    double sum2 = 0.0;
    for (std::size_t i = 0; i < pairs.a.size(); ++i) {
        const dvec3 d = pairs.a[i] - transformPoint(aFromB, pairs.b[i]);
        sum2 += glm::dot(d, d);
    }
    return std::sqrt(sum2 / double(pairs.a.size()));
}

Registration registrationFromLandmarks(std::vector<PhaseLandmarks> phases, LandmarkFit fit, bool pooled) {
    if (phases.empty()) throw std::invalid_argument("landmarks: no phases given");
    std::sort(phases.begin(), phases.end(),
              [](const PhaseLandmarks& x, const PhaseLandmarks& y) { return x.phase < y.phase; });
    Registration reg;
    if (pooled) {
        LandmarkPairs all;
        for (const PhaseLandmarks& p : phases) {
            all.a.insert(all.a.end(), p.pairs.a.begin(), p.pairs.a.end());
            all.b.insert(all.b.end(), p.pairs.b.begin(), p.pairs.b.end());
        }
        reg.phases = {0.0};
        reg.referenceFromModality = {fitLandmarks(all, fit).aFromB};
        return reg;
    }
    for (const PhaseLandmarks& p : phases) {
        reg.phases.push_back(p.phase);
        reg.referenceFromModality.push_back(fitLandmarks(p.pairs, fit).aFromB);
    }
    reg.validate();  // distinct phases in [0,1)
    return reg;
}

}  // namespace phasecast::fusion
