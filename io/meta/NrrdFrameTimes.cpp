#include "io/meta/NrrdFrameTimes.h"

#include "io/FramePhases.h"
#include "io/InputError.h"
#include "io/TextFields.h"

namespace phasecast::io {

void applyNrrdFrameTimes(const NrrdHeader& h, const NrrdLayout& L, fusion::VolumeSequence& seq, const std::filesystem::path& file) {
    if (L.frameAxis < 0 || seq.frameCount() < 2) return;
    const std::string axis = "axis " + std::to_string(L.frameAxis) + " ";
    const std::string* type = h.keyValue(axis + "index type");
    const std::string* values = h.keyValue(axis + "index values");
    if (!values || (type && lowercase(*type) != "numeric")) return;
    const std::string* quantity = h.keyValue(axis + "quantity");
    if (quantity && lowercase(*quantity) != "time") return;  // a list over something else (e.g. b-values)
    const std::string unit = h.keyValue(axis + "unit") ? lowercase(*h.keyValue(axis + "unit")) : "s";  // Slicer's default
    const double toMs = unit == "ms" || unit == "msec" ? 1.0 : unit == "s" || unit == "sec" || unit == "second" || unit == "seconds" ? 1000.0 : 0.0;
    const std::string field = axis + "index values";
    if (toMs == 0.0) throw InputError(file, axis + "unit", "expected s or ms for a time index, found '" + unit.substr(0, 20) + "'");
    const std::vector<double> times = parseNumbers(*values, file, field, int(seq.frameCount()));
    std::vector<double> starts;
    for (double t : times) {
        starts.push_back((t - times.front()) * toMs);
        if (starts.size() > 1 && !(starts.back() > starts[starts.size() - 2]))
            throw InputError(file, field, "the frame times must increase");
    }
    assignCinePhases(seq, starts, 0.0);  // one cycle over the sequence, assumed
    seq.frameTimeMs = starts.back() / double(starts.size() - 1);
}

}  // namespace phasecast::io
