#include "fusion/Measurements.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

constexpr double PhaseTolerance = 1e-6;

bool finite(const dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::size_t measurementPointCount(MeasurementKind kind) { return kind == MeasurementKind::Distance ? 2 : 3; }

double distanceMm(const dvec3& a, const dvec3& b) { return glm::length(b - a); }

double angleDegrees(const dvec3& a, const dvec3& vertex, const dvec3& c) {
    const dvec3 u = a - vertex, v = c - vertex;
    const double lu = glm::length(u), lv = glm::length(v);
    if (!(lu > 1e-9 && lv > 1e-9)) throw std::invalid_argument("an angle's end point lies on its vertex");
    // atan2 of |u x v| and u . v: accurate near 0 and 180 degrees, where acos of the cosine is not.
    return glm::degrees(std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));
}

double measurementValue(MeasurementKind kind, const MeasurementPoints& set) {
    if (set.points.size() != measurementPointCount(kind)) throw std::invalid_argument("wrong number of points");
    return kind == MeasurementKind::Distance ? distanceMm(set.points[0], set.points[1])
                                             : angleDegrees(set.points[0], set.points[1], set.points[2]);
}

const char* measurementUnit(MeasurementKind kind) { return kind == MeasurementKind::Distance ? "mm" : "\xC2\xB0"; }

std::string measurementLabel(const Measurement& m, double value) {
    char text[48];
    std::snprintf(text, sizeof text, m.kind == MeasurementKind::Distance ? " %.1f mm" : " %.1f\xC2\xB0", value);
    return m.name + text;
}

void validateMeasurement(const Measurement& m) {
    if (m.name.empty()) throw std::invalid_argument("a measurement needs a name");
    if (m.sets.empty()) throw std::invalid_argument("measurement " + m.name + " has no points");
    if (!m.perPhase && m.sets.size() != 1) throw std::invalid_argument("measurement " + m.name + " is for all phases but has several point sets");
    if (m.sets.size() > MaxMeasurementPhases) throw std::invalid_argument("measurement " + m.name + " has more than 256 phases");
    for (std::size_t i = 0; i < m.sets.size(); ++i) {
        const MeasurementPoints& s = m.sets[i];
        if (s.points.size() != measurementPointCount(m.kind))
            throw std::invalid_argument("measurement " + m.name + ": a " + (m.kind == MeasurementKind::Distance ? "distance needs 2" : "angle needs 3") + " points");
        for (const dvec3& p : s.points)
            if (!finite(p)) throw std::invalid_argument("measurement " + m.name + " has a non-finite point");
        if (m.kind == MeasurementKind::Angle) angleDegrees(s.points[0], s.points[1], s.points[2]);
        if (!m.perPhase) continue;
        if (!(s.phase >= 0.0 && s.phase < 1.0)) throw std::invalid_argument("measurement " + m.name + ": a phase outside [0,1)");
        if (i > 0 && !(s.phase > m.sets[i - 1].phase + PhaseTolerance))
            throw std::invalid_argument("measurement " + m.name + ": phases must be distinct and ascending");
    }
}

const MeasurementPoints* pointsAtPhase(const Measurement& m, double shownPhase) {
    if (m.sets.empty()) return nullptr;
    if (!m.perPhase) return &m.sets[0];
    for (const MeasurementPoints& s : m.sets)
        if (std::abs(s.phase - shownPhase) <= PhaseTolerance) return &s;
    return nullptr;
}

void setPointsAtPhase(Measurement& m, double phase, std::vector<dvec3> points) {
    if (!m.perPhase) {
        m.sets = {{0.0, std::move(points)}};
        return;
    }
    for (MeasurementPoints& s : m.sets)
        if (std::abs(s.phase - phase) <= PhaseTolerance) {
            s.points = std::move(points);
            return;
        }
    const auto at = std::find_if(m.sets.begin(), m.sets.end(), [&](const MeasurementPoints& s) { return s.phase > phase; });
    m.sets.insert(at, {phase, std::move(points)});
}

std::vector<MeasurementRow> measurementTable(const Measurement& m) {
    std::vector<MeasurementRow> rows;
    for (const MeasurementPoints& s : m.sets) rows.push_back({s.phase, measurementValue(m.kind, s)});
    return rows;
}

}  // namespace phasecast::fusion
