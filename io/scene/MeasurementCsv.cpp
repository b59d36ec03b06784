#include "io/scene/MeasurementCsv.h"

#include <cstdio>

namespace phasecast::io {

namespace {

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string fixed(double v, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

}  // namespace

std::string measurementTableCsv(const fusion::MeasurementPhaseTable& table) {
    std::string out = "frame,phase,event";
    for (std::size_t c = 0; c < table.names.size(); ++c) {
        out += ',';
        out += csvField(table.names[c] + (table.kinds[c] == fusion::MeasurementKind::Angle ? " (deg)" : " (mm)"));
    }
    out += '\n';
    for (const fusion::MeasurementPhaseRow& row : table.rows) {
        out += std::to_string(row.frame);
        out += ',';
        out += fixed(row.phase, 4);
        out += ',';
        out += fusion::cardiacEventTag(row.event);
        for (const std::optional<double>& v : row.values) {
            out += ',';
            if (v) out += fixed(*v, 2);
        }
        out += '\n';
    }
    return out;
}

void writeMeasurementTableCsv(const fusion::MeasurementPhaseTable& table, const std::filesystem::path& file, Overwrite overwrite) {
    writeOutputFile(file, overwrite, measurementTableCsv(table));
}

}  // namespace phasecast::io
