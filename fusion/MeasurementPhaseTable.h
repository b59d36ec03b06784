// The scene's measurements over the cardiac cycle, as a reader follows a dimension from ED to
// ES: one row per frame of the reference (MR) sequence, one column per measurement, the value of
// the measurement's point set at that frame's phase (a measurement for all phases has the same
// value at every frame; a per-phase one only at the frames it was placed on), and which row is
// end-diastole or end-systole (fusion/CardiacEvents.h). The viewer's table and its CSV read this.
#pragma once

#include "fusion/CardiacEvents.h"
#include "fusion/Measurements.h"
#include "fusion/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

struct MeasurementPhaseRow {
    std::size_t frame = 0;   // index in the reference sequence
    double phase = 0.0;      // that frame's phase, [0,1)
    CardiacEvent event = CardiacEvent::None;
    std::vector<std::optional<double>> values;  // per column; nothing where not placed
};

struct MeasurementPhaseTable {
    std::vector<std::string> names;   // one per column: the measurement's name
    std::vector<MeasurementKind> kinds;
    std::vector<MeasurementPhaseRow> rows;
};

// Empty (no rows) without a reference sequence.
MeasurementPhaseTable measurementPhaseTable(const Scene& scene);

// The change of column `column` from ED to ES (ES minus ED), when both rows have a value: a
// diameter's systolic shortening.
std::optional<double> endDiastoleToEndSystole(const MeasurementPhaseTable& table, std::size_t column);

}  // namespace phasecast::fusion
