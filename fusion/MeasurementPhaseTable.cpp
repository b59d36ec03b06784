#include "fusion/MeasurementPhaseTable.h"

namespace phasecast::fusion {

MeasurementPhaseTable measurementPhaseTable(const Scene& scene) {
    MeasurementPhaseTable table;
    for (const Measurement& m : scene.measurements) {
        table.names.push_back(m.name);
        table.kinds.push_back(m.kind);
    }
    const VolumeSequence* reference = scene.referenceSequence();
    if (!reference) return table;
    const std::vector<double>& phases = reference->framePhases;
    for (std::size_t k = 0; k < phases.size(); ++k) {
        MeasurementPhaseRow row;
        row.frame = k;
        row.phase = phases[k];
        row.event = cardiacEventAt(scene, phases[k]);
        for (const Measurement& m : scene.measurements) {
            const MeasurementPoints* set = pointsAtPhase(m, phases[k]);
            if (set && set->points.size() == measurementPointCount(m.kind)) row.values.push_back(measurementValue(m.kind, *set));
            else row.values.emplace_back();
        }
        table.rows.push_back(std::move(row));
    }
    return table;
}

std::optional<double> endDiastoleToEndSystole(const MeasurementPhaseTable& table, std::size_t column) {
    std::optional<double> ed, es;
    for (const MeasurementPhaseRow& row : table.rows) {
        if (column >= row.values.size() || !row.values[column]) continue;
        if (row.event == CardiacEvent::EndDiastole && !ed) ed = row.values[column];
        if (row.event == CardiacEvent::EndSystole && !es) es = row.values[column];
    }
    if (!ed || !es) return std::nullopt;
    return *es - *ed;
}

}  // namespace phasecast::fusion
