#include "io/scene/LandmarkFile.h"

#include "io/InputError.h"
#include "io/InputFiles.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace phasecast::io {

LandmarkFile parseLandmarkPairs(const std::string& text, const std::filesystem::path& file) {
    LandmarkFile out;
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        for (char& c : line)
            if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
        std::istringstream words(line);
        std::vector<double> v;
        std::string word, role;
        while (words >> word) {
            if (v.size() == 6) {
                role = word;
                if (words >> word) throw InputError(file, "line " + std::to_string(n), "unexpected text after the role: '" + word + "'");
                break;
            }
            std::size_t used = 0;
            double x = 0;
            try {
                x = std::stod(word, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != word.size() || !std::isfinite(x))
                throw InputError(file, "line " + std::to_string(n), "expected a number, found '" + word + "'");
            v.push_back(x);
        }
        if (v.empty()) continue;
        if (v.size() != 6) throw InputError(file, "line " + std::to_string(n), "expected 6 coordinates (MR x y z, US x y z)");
        if (!role.empty() && role != "fit" && role != "test")
            throw InputError(file, "line " + std::to_string(n), "the role must be 'fit' or 'test', found '" + role + "'");
        fusion::LandmarkPairs& target = role == "test" ? out.heldOut : out.fit;
        target.a.emplace_back(v[0], v[1], v[2]);
        target.b.emplace_back(v[3], v[4], v[5]);
        if (out.fit.a.size() + out.heldOut.a.size() > 100000) throw InputError(file, "", "more than 100000 pairs");
    }
    if (out.fit.a.size() < 3) throw InputError(file, "", "at least 3 pairs to fit are needed, found " + std::to_string(out.fit.a.size()));
    return out;
}

LandmarkFile readLandmarkPairs(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "no such file or it cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str().size() > (64u << 20)) throw InputError(file, "", "larger than 64 MiB: not a landmark file");
    return parseLandmarkPairs(s.str(), file);
}

}  // namespace phasecast::io
