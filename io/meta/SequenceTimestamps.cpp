#include "io/meta/SequenceTimestamps.h"

#include "io/FramePhases.h"
#include "io/InputError.h"
#include "io/TextFields.h"

#include <charconv>
#include <cstdio>

namespace phasecast::io {

std::vector<double> sequenceTimestamps(const std::vector<std::pair<std::string, std::string>>& fields, std::size_t frameCount,
                                       const std::filesystem::path& file) {
    std::vector<double> times(frameCount, 0.0);
    std::vector<bool> has(frameCount, false);
    bool any = false;
    for (const auto& [key, value] : fields) {
        if (!startsWith(key, "Seq_Frame") || !endsWith(key, "_Timestamp")) continue;
        const std::size_t digits = 9, underscore = key.find('_', digits);
        if (key.substr(underscore + 1) != "Timestamp") continue;  // UnfilteredTimestamp and the like
        std::size_t frame = 0;
        const auto [p, ec] = std::from_chars(key.data() + digits, key.data() + underscore, frame);
        if (underscore == digits || ec != std::errc() || p != key.data() + underscore)
            throw InputError(file, key.substr(0, 60), "the frame number is not a number");
        if (frame >= frameCount)
            throw InputError(file, key.substr(0, 60), "frame " + std::to_string(frame) + " is beyond the " + std::to_string(frameCount) + " frames of the image");
        times[frame] = parseNumber(value, file, key);
        has[frame] = any = true;
    }
    if (!any) return {};
    for (std::size_t frame = 0; frame < frameCount; ++frame)
        if (!has[frame]) {
            char field[40];
            std::snprintf(field, sizeof field, "Seq_Frame%04zu_Timestamp", frame);  // as PLUS writes it
            throw InputError(file, field, "missing: the image holds " + std::to_string(frameCount) + " frames but this one has no timestamp");
        }
    return times;
}

void applySequenceTimestamps(fusion::VolumeSequence& seq, const std::vector<double>& t) {
    if (t.size() < 2 || t.size() != seq.frameCount()) return;
    for (std::size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1])) return;
    std::vector<double> startsMs;
    for (double s : t) startsMs.push_back(1000.0 * (s - t.front()));
    assignCinePhases(seq, startsMs, 0.0);
    seq.frameTimeMs = startsMs.back() / double(t.size() - 1);
}

}  // namespace phasecast::io
