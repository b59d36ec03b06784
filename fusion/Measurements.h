// Measurements a reader places on the data, as 3D Slicer's Markups module and ITK-SNAP offer
// them: a distance (a line between two points) and an angle (three points, the angle at the
// second), in the reference world (mm, LPS). A measurement is either one point set for every
// phase, or one point set per reference (MR) frame phase, so that a dimension is followed over
// the cycle (an LV diameter from ED to ES). Plain data and math; no GL, no file format.
#pragma once

#include "fusion/Math.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

enum class MeasurementKind {
    Distance,  // two points; mm
    Angle,     // three points, the angle at the second; degrees
};

// 2 for a distance, 3 for an angle.
std::size_t measurementPointCount(MeasurementKind kind);

// The points of a measurement at one phase (of a measurement kept per phase) or at all phases.
struct MeasurementPoints {
    double phase = 0.0;        // in [0,1): a reference frame's phase; ignored unless per phase
    std::vector<dvec3> points; // world, mm, LPS; measurementPointCount(kind) of them
    bool operator==(const MeasurementPoints&) const = default;
};

// The bound on measurements in one scene or markups file, and on a per-phase measurement's
// phases (a cine has at most 256 frames: fusion/Phantom.h, the readers' frame bounds).
inline constexpr std::size_t MaxMeasurements = 1000;
inline constexpr std::size_t MaxMeasurementPhases = 256;

struct Measurement {
    std::string name;  // shown with its value: "LV 48.2 mm"
    MeasurementKind kind = MeasurementKind::Distance;
    bool perPhase = false;  // false: sets[0] holds for every phase
    std::vector<MeasurementPoints> sets;  // per phase: ascending phases, one set per phase
    bool operator==(const Measurement&) const = default;
};

// |b - a| in mm.
double distanceMm(const dvec3& a, const dvec3& b);
// The angle a-vertex-c in degrees, [0, 180]; throws std::invalid_argument where a or c is the
// vertex (no direction, so no angle).
double angleDegrees(const dvec3& a, const dvec3& vertex, const dvec3& c);
// The value of one point set: mm for a distance, degrees for an angle.
double measurementValue(MeasurementKind kind, const MeasurementPoints& set);
// "mm" or the degree sign (UTF-8).
const char* measurementUnit(MeasurementKind kind);
// "LV 48.2 mm", "apex 31.5°": one decimal, as Slicer shows them.
std::string measurementLabel(const Measurement& m, double value);

// Throws std::invalid_argument (saying what) for an empty name, a wrong point count, a
// non-finite point, an angle without direction, no set, several sets of a measurement that is
// not per phase, phases outside [0,1), repeated or unsorted, or over MaxMeasurementPhases.
void validateMeasurement(const Measurement& m);

// The point set shown at reference phase `shownPhase` (the phase of the reference frame on
// screen): the only set of a measurement for all phases, else the set placed at that phase
// (within 1e-6), else nothing (the measurement was not placed on that frame).
const MeasurementPoints* pointsAtPhase(const Measurement& m, double shownPhase);
// Places (or replaces) the set of phase `phase` of a per-phase measurement, keeping them
// sorted; for a measurement for all phases, replaces its one set.
void setPointsAtPhase(Measurement& m, double phase, std::vector<dvec3> points);

// A measurement's value over the cycle: one row per point set, by ascending phase.
struct MeasurementRow {
    double phase = 0.0;
    double value = 0.0;
};
std::vector<MeasurementRow> measurementTable(const Measurement& m);

}  // namespace phasecast::fusion
