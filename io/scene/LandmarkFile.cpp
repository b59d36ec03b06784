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
        if (out.fit.a.size() + out.heldOut.a.size() > MaxLandmarkPoints)
            throw InputError(file, "line " + std::to_string(n), "more than " + std::to_string(MaxLandmarkPoints) + " pairs: not a landmark file");
    }
    if (out.fit.a.size() < 3) throw InputError(file, "", "at least 3 pairs to fit are needed, found " + std::to_string(out.fit.a.size()));
    return out;
}

std::string readLandmarkFileText(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(file, "", "cannot be read: " + ec.message());
    if (size > MaxLandmarkFileBytes)
        throw InputError(file, "", std::to_string(size >> 20) + " MiB, larger than " + std::to_string(MaxLandmarkFileBytes >> 20) +
                                       " MiB: not a landmark file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "no such file or it cannot be read");
    std::string text(std::size_t(size), '\0');
    in.read(text.data(), std::streamsize(size));
    text.resize(std::size_t(in.gcount()));  // a file that shrank meanwhile reads as what is there
    return text;
}

LandmarkFile readLandmarkPairs(const std::filesystem::path& file) { return parseLandmarkPairs(readLandmarkFileText(file), file); }

}  // namespace phasecast::io
