#include "io/JsonFields.h"

#include "io/InputError.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace phasecast::io {

namespace {
struct TooDeep {};

// Where the parser is, as a JSON pointer, kept up to date from the parser's events: nlohmann
// refuses a number out of range (1e999) without saying where it was.
class PointerTracker {
public:
    // `depth` is nlohmann's: the number of arrays and objects around the event, so an array or
    // object that starts at depth MaxJsonDepth would be one level too many.
    bool onEvent(int depth, Json::parse_event_t event, const Json& parsed) {
        using E = Json::parse_event_t;
        if ((event == E::object_start || event == E::array_start) && std::size_t(depth) >= MaxJsonDepth) throw TooDeep{};
        switch (event) {
        case E::object_start: levels_.push_back({false, "", 0}); break;
        case E::array_start: levels_.push_back({true, "", 0}); break;
        case E::key:
            if (!levels_.empty() && parsed.is_string()) levels_.back().key = parsed.get<std::string>();
            break;
        case E::object_end:
        case E::array_end:
            if (!levels_.empty()) levels_.pop_back();
            [[fallthrough]];
        case E::value:
            if (!levels_.empty() && levels_.back().array) ++levels_.back().count;
            break;
        }
        return true;
    }
    std::string pointer() const {
        std::string p;
        for (const Level& l : levels_) p = l.array ? childPointer(p, l.count) : childPointer(p, l.key);
        return p.empty() ? "/" : p;
    }

private:
    struct Level {
        bool array;
        std::string key;
        std::size_t count;
    };
    std::vector<Level> levels_;
};
}  // namespace

Json parseJsonText(const std::string& text, const std::filesystem::path& file) {
    PointerTracker where;
    try {
        return Json::parse(text, [&](int depth, Json::parse_event_t event, Json& parsed) { return where.onEvent(depth, event, parsed); });
    } catch (const TooDeep&) {
        throw InputError(file, where.pointer(), "arrays and objects nested more than " + std::to_string(MaxJsonDepth) +
                                                    " levels deep: not a phasecast file");
    } catch (const Json::out_of_range& e) {
        // "[json.exception.out_of_range.406] number overflow parsing '1e999'": keep the token.
        std::string what = e.what();
        const std::size_t bracket = what.find("] ");
        if (bracket != std::string::npos) what = what.substr(bracket + 2);
        throw InputError(file, where.pointer(), what + " (expected a finite number)");
    } catch (const Json::parse_error& e) {
        // e.byte is the 1-based offset of the character where parsing stopped.
        std::size_t line = 1, column = 1;
        const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        for (std::size_t i = 0; i < end; ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        // nlohmann's text reads "[json.exception.parse_error.101] parse error at line 3, column 5:
        // syntax error while parsing ..."; keep the part after the position.
        std::string what = e.what();
        const std::size_t colon = what.find(": ");
        if (colon != std::string::npos) what = what.substr(colon + 2);
        throw InputError(file, "line " + std::to_string(line) + ", column " + std::to_string(column),
                         "JSON syntax error: " + what);
    }
}

std::string childPointer(const std::string& pointer, const std::string& key) {
    std::string escaped;
    for (char c : key) {
        if (c == '~') escaped += "~0";
        else if (c == '/') escaped += "~1";
        else escaped += c;
    }
    return pointer + "/" + escaped;
}

std::string childPointer(const std::string& pointer, std::size_t index) {
    return pointer + "/" + std::to_string(index);
}

void failAt(const std::filesystem::path& file, const std::string& pointer, const std::string& expected) {
    throw InputError(file, pointer.empty() ? "/" : pointer, expected);
}

double jsonNumber(const Json& v, const std::filesystem::path& file, const std::string& pointer) {
    if (!v.is_number()) failAt(file, pointer, "expected a number, found " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) failAt(file, pointer, "expected a finite number");
    return d;
}

const Json& jsonArray(const Json& v, const std::filesystem::path& file, const std::string& pointer) {
    if (!v.is_array()) failAt(file, pointer, "expected an array, found " + std::string(v.type_name()));
    return v;
}

dvec3 jsonVec3(const Json& v, const std::filesystem::path& file, const std::string& pointer) {
    if (!v.is_array() || v.size() != 3) failAt(file, pointer, "expected an array of 3 numbers [x, y, z]");
    return {jsonNumber(v[0], file, childPointer(pointer, 0)), jsonNumber(v[1], file, childPointer(pointer, 1)),
            jsonNumber(v[2], file, childPointer(pointer, 2))};
}

dmat4 jsonMatrix(const Json& v, const std::filesystem::path& file, const std::string& pointer) {
    if (!v.is_array() || v.size() != 4) failAt(file, pointer, "expected a 4x4 matrix: 4 rows of 4 numbers");
    dmat4 m(1.0);
    for (int r = 0; r < 4; ++r) {
        const std::string rowPointer = childPointer(pointer, std::size_t(r));
        if (!v[r].is_array() || v[r].size() != 4) failAt(file, rowPointer, "expected a row of 4 numbers");
        for (int c = 0; c < 4; ++c) m[c][r] = jsonNumber(v[r][c], file, childPointer(rowPointer, std::size_t(c)));
    }
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        failAt(file, childPointer(pointer, 3), "expected the last row [0, 0, 0, 1] (an affine transform)");
    if (std::abs(glm::determinant(dmat3(m))) < 1e-12) failAt(file, pointer, "the matrix is not invertible");
    return m;
}

OrderedJson toJson(const dvec3& v) { return OrderedJson::array({v.x, v.y, v.z}); }

OrderedJson matrixToJson(const dmat4& m) {
    OrderedJson rows = OrderedJson::array();
    for (int r = 0; r < 4; ++r) rows.push_back(OrderedJson::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
    return rows;
}

namespace {

bool isFlat(const OrderedJson& v) {
    if (!v.is_array()) return false;
    for (const auto& e : v)
        if (e.is_structured()) return false;
    return true;
}

void pretty(const OrderedJson& v, int indent, std::string& out) {
    const std::string pad(std::size_t(indent) + 2, ' '), close(std::size_t(indent), ' ');
    if (v.is_object()) {
        if (v.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        std::size_t i = 0;
        for (auto it = v.begin(); it != v.end(); ++it, ++i) {
            out.append(pad).append(OrderedJson(it.key()).dump()).append(": ");
            pretty(it.value(), indent + 2, out);
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += close + "}";
    } else if (isFlat(v)) {
        out += "[";
        for (std::size_t i = 0; i < v.size(); ++i) out.append(i ? ", " : "").append(v[i].dump());
        out += "]";
    } else if (v.is_array()) {
        if (v.empty()) {
            out += "[]";
            return;
        }
        out += "[\n";
        for (std::size_t i = 0; i < v.size(); ++i) {
            out += pad;
            pretty(v[i], indent + 2, out);
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += close + "]";
    } else {
        out += v.dump();
    }
}

}  // namespace

std::string prettyJson(const OrderedJson& value) {
    std::string out;
    pretty(value, 0, out);
    return out + "\n";
}

JsonObject::JsonObject(const Json& value, std::filesystem::path file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {
    if (!value.is_object()) failAt(file_, pointer_, "expected an object, found " + std::string(value.type_name()));
}

bool JsonObject::has(const std::string& key) const { return value_->contains(key); }

const Json* JsonObject::find(const std::string& key) {
    read_.insert(key);
    const auto it = value_->find(key);
    return it == value_->end() ? nullptr : &*it;
}

const Json& JsonObject::require(const std::string& key) {
    const Json* v = find(key);
    if (!v) failAt(file_, pointer(key), "missing (required)");
    return *v;
}

void JsonObject::fail(const std::string& key, const std::string& expected) const {
    failAt(file_, key.empty() ? pointer_ : pointer(key), expected);
}

double JsonObject::number(const std::string& key, double fallback) {
    const Json* v = find(key);
    return v ? jsonNumber(*v, file_, pointer(key)) : fallback;
}

namespace {
// Range bounds as people write them: 0 and 400, not 0.0 and 400.0.
std::string formatNumber(double v) {
    std::ostringstream out;
    out << std::setprecision(15) << v;
    return out.str();
}
}  // namespace

double JsonObject::numberIn(const std::string& key, double fallback, double lo, double hi, bool loOpen) {
    const Json* v = find(key);
    if (!v) return fallback;
    const std::string range = std::string(loOpen ? "(" : "[") + formatNumber(lo) + "," + formatNumber(hi) + "]";
    if (!v->is_number()) fail(key, "expected a number in " + range + ", found " + std::string(v->type_name()));
    const double d = jsonNumber(*v, file_, pointer(key));
    if (!(loOpen ? d > lo : d >= lo) || !(d <= hi)) fail(key, "expected a number in " + range + ", found " + v->dump());
    return d;
}

long long JsonObject::integer(const std::string& key, long long fallback, long long lo, long long hi) {
    const Json* v = find(key);
    if (!v) return fallback;
    std::string range = "[";
    range.append(std::to_string(lo)).append(",").append(std::to_string(hi)).append("]");
    if (!v->is_number_integer()) fail(key, "expected an integer in " + range + ", found " + v->dump());
    const auto i = v->get<long long>();
    if (i < lo || i > hi) fail(key, "expected an integer in " + range + ", found " + v->dump());
    return i;
}

bool JsonObject::boolean(const std::string& key, bool fallback) {
    const Json* v = find(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "expected true or false, found " + std::string(v->type_name()));
    return v->get<bool>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) {
    const Json* v = find(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, "expected a string, found " + std::string(v->type_name()));
    return v->get<std::string>();
}

std::string JsonObject::requireString(const std::string& key) {
    const Json& v = require(key);
    if (!v.is_string()) fail(key, "expected a string, found " + std::string(v.type_name()));
    return v.get<std::string>();
}

std::string JsonObject::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& names) {
    const Json* v = find(key);
    if (!v) return fallback;
    std::string list;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on literal + std::string.
    for (const auto& n : names) {
        if (!list.empty()) list.append(", ");
        list.append("\"").append(n).append("\"");
    }
    if (!v->is_string()) fail(key, "expected one of " + list + ", found " + std::string(v->type_name()));
    const std::string s = v->get<std::string>();
    for (const auto& n : names)
        if (s == n) return s;
    fail(key, "expected one of " + list + ", found \"" + s + "\"");
}

dvec3 JsonObject::vec3(const std::string& key, const dvec3& fallback) {
    const Json* v = find(key);
    return v ? jsonVec3(*v, file_, pointer(key)) : fallback;
}

std::vector<double> JsonObject::numbers(const std::string& key) {
    const Json* v = find(key);
    std::vector<double> out;
    if (!v) return out;
    if (!v->is_array()) fail(key, "expected an array of numbers, found " + std::string(v->type_name()));
    for (std::size_t i = 0; i < v->size(); ++i) out.push_back(jsonNumber((*v)[i], file_, childPointer(pointer(key), i)));
    return out;
}

JsonObject JsonObject::object(const std::string& key) { return JsonObject(require(key), file_, pointer(key)); }

std::optional<JsonObject> JsonObject::optionalObject(const std::string& key) {
    const Json* v = find(key);
    if (!v) return std::nullopt;
    return JsonObject(*v, file_, pointer(key));
}

void JsonObject::rejectUnknownKeys() const {
    for (auto it = value_->begin(); it != value_->end(); ++it) {
        if (read_.count(it.key())) continue;
        std::string known;
        for (const auto& k : read_) {
            if (!known.empty()) known.append(", ");
            known.append(k);
        }
        failAt(file_, pointer(it.key()), "unknown key (known here: " + known + ")");
    }
}

}  // namespace phasecast::io
