#include "fusion/Landmarks.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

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
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const dvec3& p : points) {
        const Eigen::Vector3d d(p.x - centre.x, p.y - centre.y, p.z - centre.z);
        cov += d * d.transpose();
    }
    const Eigen::Vector3d values = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
    // Ascending: values(2) is the largest extent, values(1) the second.
    if (!(values(2) > 0.0) || values(1) < 1e-6 * values(2))
        throw std::invalid_argument(std::string("landmarks: the points in ") + which +
                                    " are collinear or coincide; pick at least 3 points not on one line");
}

Eigen::Matrix3Xd columns(const std::vector<dvec3>& points) {
    Eigen::Matrix3Xd m(3, Eigen::Index(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) m.col(Eigen::Index(i)) << points[i].x, points[i].y, points[i].z;
    return m;
}

}  // namespace

LandmarkFitResult fitLandmarks(const LandmarkPairs& pairs, LandmarkFit fit) {
    checkPairs(pairs);
    checkSpread(pairs.a, centroid(pairs.a), "A");
    checkSpread(pairs.b, centroid(pairs.b), "B");

    // Umeyama (1991), the least-squares rotation (never a reflection), translation and, for a
    // similarity, isotropic scale taking the B points onto the A points.
    const Eigen::Matrix4d aFromB = Eigen::umeyama(columns(pairs.b), columns(pairs.a), fit == LandmarkFit::Similarity);
    LandmarkFitResult out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.aFromB[c][r] = aFromB(r, c);
    out.scale = fit == LandmarkFit::Similarity ? std::cbrt(glm::determinant(dmat3(out.aFromB))) : 1.0;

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
