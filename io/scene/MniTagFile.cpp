#include "io/scene/MniTagFile.h"

#include "io/InputError.h"
#include "io/InputFiles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

namespace phasecast::io {

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// RAS (on disk) and LPS (inside) differ in the signs of x and y; the map is its own inverse.
dvec3 flipRasLps(const dvec3& p) { return {-p.x, -p.y, p.z}; }

struct PointLine {
    std::vector<double> numbers;
    std::string label;
    bool hasLabel = false;
    bool ends = false;  // the line closes the points with ';'
};

PointLine parsePointLine(const std::string& line, const std::filesystem::path& file, const std::string& where) {
    PointLine out;
    std::size_t i = 0;
    while (i < line.size()) {
        const char c = line[i];
        if (c == ' ' || c == '\t' || c == '\r') {
            ++i;
        } else if (c == ';') {
            if (!trim(line.substr(i + 1)).empty()) throw InputError(file, where, "unexpected text after the closing ';'");
            out.ends = true;
            break;
        } else if (c == '"') {
            if (out.hasLabel) throw InputError(file, where, "a point has one label");
            const auto close = line.find('"', i + 1);
            if (close == std::string::npos) throw InputError(file, where, "a label's closing quote is missing");
            out.label = line.substr(i + 1, close - i - 1);
            out.hasLabel = true;
            i = close + 1;
        } else {
            if (out.hasLabel) throw InputError(file, where, "expected the label last on the point's line");
            std::size_t end = i;
            while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != ';' && line[end] != '"' &&
                   line[end] != '\r')
                ++end;
            const std::string word = line.substr(i, end - i);
            std::size_t used = 0;
            double v = 0.0;
            try {
                v = std::stod(word, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != word.size() || !std::isfinite(v)) throw InputError(file, where, "expected a number, found '" + word + "'");
            out.numbers.push_back(v);
            i = end;
        }
    }
    return out;
}

// "Volumes = 2;" -> 2; nothing when the line is not the volume count.
std::optional<int> volumeCount(const std::string& line, const std::filesystem::path& file, const std::string& where) {
    if (line.rfind("Volumes", 0) != 0) return std::nullopt;
    std::string rest = trim(line.substr(7));
    if (rest.empty() || rest[0] != '=') throw InputError(file, where, "expected 'Volumes = 1;' or 'Volumes = 2;'");
    rest = trim(rest.substr(1));
    if (rest != "1;" && rest != "2;" && rest != "1" && rest != "2")
        throw InputError(file, where, "expected 'Volumes = 1;' or 'Volumes = 2;', found '" + line + "'");
    return rest[0] - '0';
}

}  // namespace

MniTagPoints parseMniTagFile(const std::string& text, const std::filesystem::path& file) {
    if (text.size() > kMaxTagFileBytes) throw InputError(file, "", "larger than 16 MiB: not a tag point file");
    std::istringstream in(text);
    std::string line;
    int n = 0;
    const auto where = [&] { return "line " + std::to_string(n); };
    if (!std::getline(in, line) || trim(line) != "MNI Tag Point File")
        throw InputError(file, "line 1", "expected 'MNI Tag Point File' (an MNI .tag file)");
    ++n;
    MniTagPoints out;
    bool haveVolumes = false, inPoints = false, closed = false;
    while (std::getline(in, line)) {
        ++n;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '%') continue;  // blank lines and comments
        if (closed) throw InputError(file, where(), "unexpected text after the points' closing ';'");
        if (!inPoints) {
            if (const auto v = volumeCount(t, file, where())) {
                out.volumes = *v, haveVolumes = true;
            } else if (t.rfind("Points", 0) == 0 && trim(t.substr(6)).rfind('=', 0) == 0) {
                if (!haveVolumes) throw InputError(file, where(), "expected 'Volumes = 1;' or 'Volumes = 2;' before the points");
                inPoints = true;
                const std::string after = trim(trim(t.substr(6)).substr(1));
                if (after == ";") closed = true;
                else if (!after.empty()) throw InputError(file, where(), "expected the points on the lines after 'Points ='");
            } else {
                throw InputError(file, where(), "expected 'Volumes = N;' or 'Points =', found '" + t + "'");
            }
            continue;
        }
        const PointLine p = parsePointLine(t, file, where());
        closed = p.ends;
        if (p.numbers.empty() && !p.hasLabel) continue;  // a lone ';'
        const std::size_t coords = 3 * std::size_t(out.volumes);
        // Coordinates, then optionally weight, structure id and patient id (MINC's optional fields).
        if (p.numbers.size() != coords && p.numbers.size() != coords + 3)
            throw InputError(file, where(), "expected " + std::to_string(coords) + " coordinates" +
                                                (out.volumes == 2 ? " (x y z of each volume)" : " (x y z)") +
                                                ", optionally followed by weight, structure id and patient id; found " +
                                                std::to_string(p.numbers.size()) + " numbers");
        if (out.first.size() >= kMaxTagPoints) throw InputError(file, where(), "more than " + std::to_string(kMaxTagPoints) + " points");
        out.first.push_back(flipRasLps({p.numbers[0], p.numbers[1], p.numbers[2]}));
        if (out.volumes == 2) out.second.push_back(flipRasLps({p.numbers[3], p.numbers[4], p.numbers[5]}));
        out.labels.push_back(p.label);
    }
    if (!inPoints) throw InputError(file, "", "no 'Points =' section");
    if (!closed) throw InputError(file, "line " + std::to_string(n), "the points end without the closing ';'");
    return out;
}

MniTagPoints readMniTagFile(const std::filesystem::path& file) {
    return parseMniTagFile(readLandmarkFileText(file), file);
}

std::string formatMniTagFile(const MniTagPoints& p, const std::string& comment) {
    std::string out = "MNI Tag Point File\nVolumes = " + std::to_string(p.volumes) + ";\n";
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out += "% " + line + "\n";
    out += "\nPoints =";
    char buf[64];
    for (std::size_t i = 0; i < p.first.size(); ++i) {
        out += "\n";
        for (int v = 0; v < p.volumes; ++v) {
            const dvec3 ras = flipRasLps(v == 0 ? p.first[i] : p.second.at(i));
            std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f", ras.x, ras.y, ras.z);
            out += buf;
        }
        std::string label = i < p.labels.size() ? p.labels[i] : std::string();
        label.erase(std::remove(label.begin(), label.end(), '"'), label.end());  // a label cannot hold its quote
        label.erase(std::remove(label.begin(), label.end(), '\n'), label.end());
        out += " \"" + label + "\"";
    }
    out += ";\n";
    return out;
}

void writeMniTagFile(const MniTagPoints& points, const std::filesystem::path& file, Overwrite overwrite,
                     const std::string& comment) {
    writeOutputFile(file, overwrite, formatMniTagFile(points, comment));
}

LandmarkFile mniTagPairs(const MniTagPoints& points, const std::filesystem::path& file) {
    if (points.volumes != 2)
        throw InputError(file, "Volumes", "landmark pairs need a two-volume tag file (Volumes = 2;), this one has 1 volume");
    if (points.first.size() < 3)
        throw InputError(file, "Points", "at least 3 pairs to fit are needed, found " + std::to_string(points.first.size()));
    LandmarkFile out;
    out.fit.a = points.first;
    out.fit.b = points.second;
    return out;
}

bool isMniTagFile(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".tag";
}

}  // namespace phasecast::io
