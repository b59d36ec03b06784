// The measurements' per-phase table (fusion/MeasurementPhaseTable.h) as CSV, for a spreadsheet
// or a statistics script: a header "frame,phase,event,NAME (mm),NAME (deg),...", one row per
// reference frame, an empty cell where a per-phase measurement was not placed on that frame;
// values with 0.01 precision (a tenth of the displayed one decimal), names quoted as RFC 4180
// says where they hold a comma, a quote or a line break. Written through io/output.
#pragma once

#include "fusion/MeasurementPhaseTable.h"
#include "io/output/OutputFile.h"

#include <filesystem>
#include <string>

namespace phasecast::io {

std::string measurementTableCsv(const fusion::MeasurementPhaseTable& table);
void writeMeasurementTableCsv(const fusion::MeasurementPhaseTable& table, const std::filesystem::path& file, Overwrite overwrite);

}  // namespace phasecast::io
