#include "io/TextFields.h"

#include "io/InputError.h"

#include <charconv>
#include <cmath>

namespace phasecast::io {

std::string trimmed(std::string_view s) {
    const auto b = s.find_first_not_of(" \t\r\n\f\v");
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n\f\v");
    return std::string(s.substr(b, e - b + 1));
}

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

std::vector<std::string> tokens(std::string_view text, std::string_view extra) {
    std::vector<std::string> out;
    std::string current;
    for (char c : text) {
        const bool sep = c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\n' ||
                         extra.find(c) != std::string_view::npos;
        if (sep) {
            if (!current.empty()) out.push_back(std::move(current));
            current.clear();
        } else {
            current.push_back(c);
        }
    }
    if (!current.empty()) out.push_back(std::move(current));
    return out;
}

namespace {
bool toDouble(std::string_view t, double& v) {
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && p == t.data() + t.size() && std::isfinite(v);
}
}  // namespace

std::vector<double> parseNumbers(std::string_view text, const std::filesystem::path& file,
                                 const std::string& field, int count) {
    std::vector<double> out;
    for (const std::string& t : tokens(text)) {
        double v = 0.0;
        if (!toDouble(t, v)) throw InputError(file, field, "expected a finite number, found '" + t.substr(0, 40) + "'");
        out.push_back(v);
    }
    if (count >= 0 && out.size() != std::size_t(count))
        throw InputError(file, field, "expected " + std::to_string(count) + " numbers, found " + std::to_string(out.size()));
    return out;
}

double parseNumber(std::string_view text, const std::filesystem::path& file, const std::string& field) {
    return parseNumbers(text, file, field, 1)[0];
}

long long parseInteger(std::string_view text, const std::filesystem::path& file, const std::string& field,
                       long long lo, long long hi) {
    const std::string t = trimmed(text);
    long long v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || t.empty())
        throw InputError(file, field, "expected a whole number, found '" + t.substr(0, 40) + "'");
    if (v < lo || v > hi)
        throw InputError(file, field, "expected a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) +
                                          ", found " + t);
    return v;
}

}  // namespace phasecast::io
