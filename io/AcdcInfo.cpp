#include "io/AcdcInfo.h"

#include "io/InputError.h"
#include "io/InputFiles.h"

#include <charconv>
#include <fstream>
#include <map>

namespace phasecast::io {

namespace {
std::string trim(std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    const auto e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

double number(const std::map<std::string, std::string>& kv, const std::string& key, const std::filesystem::path& file) {
    const auto it = kv.find(key);
    if (it == kv.end()) throw InputError(file, key, "missing");
    try {
        std::size_t used = 0;
        const double v = std::stod(it->second, &used);
        if (used != it->second.size()) throw std::invalid_argument("trailing");
        return v;
    } catch (const std::exception&) {
        throw InputError(file, key, "expected a number, found '" + it->second + "'");
    }
}
}  // namespace

AcdcInfo readAcdcInfo(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::ifstream in(file);
    if (!in) throw InputError(file, "", "cannot open");
    std::map<std::string, std::string> kv;
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) {
        if (++lines > 1000) throw InputError(file, "", "too many lines for an Info.cfg");
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        kv[trim(line.substr(0, colon))] = trim(line.substr(colon + 1));
    }
    AcdcInfo info;
    const double ed = number(kv, "ED", file), es = number(kv, "ES", file), nb = number(kv, "NbFrame", file);
    if (nb < 1 || nb > 10000 || nb != int(nb)) throw InputError(file, "NbFrame", "expected a positive whole number");
    info.frameCount = int(nb);
    if (ed < 1 || ed > nb || ed != int(ed)) throw InputError(file, "ED", "expected a frame number in 1..NbFrame");
    if (es < 1 || es > nb || es != int(es)) throw InputError(file, "ES", "expected a frame number in 1..NbFrame");
    info.endDiastole = int(ed);
    info.endSystole = int(es);
    if (kv.count("Group")) info.group = kv["Group"];
    if (kv.count("Height")) info.heightCm = number(kv, "Height", file);
    if (kv.count("Weight")) info.weightKg = number(kv, "Weight", file);
    return info;
}

bool applyAcdcInfoBeside(const std::filesystem::path& imageFile, fusion::VolumeSequence& sequence) {
    const auto cfg = imageFile.parent_path() / "Info.cfg";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(cfg, ec)) return false;
    const AcdcInfo info = readAcdcInfo(cfg);
    if (std::size_t(info.frameCount) != sequence.frameCount())
        throw InputError(cfg, "NbFrame", "says " + std::to_string(info.frameCount) + " frames but " +
                                             imageFile.filename().string() + " has " + std::to_string(sequence.frameCount()));
    // ACDC cines cover one cardiac cycle with evenly spaced frames starting at ED.
    sequence.setEvenPhases();
    sequence.phaseSource = fusion::PhaseSource::AcdcInfo;
    sequence.endDiastoleFrame = info.endDiastole - 1;
    sequence.endSystoleFrame = info.endSystole - 1;
    return true;
}

}  // namespace phasecast::io
