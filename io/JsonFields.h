// Reading JSON documents into typed values with errors that point into the file: every value
// is read through a JsonObject that knows its JSON pointer ("/modalities/2/opacity"), so a
// wrong type, a value out of range or a misspelt key becomes InputError(file, pointer, what was
// expected). Syntax errors carry the line and column.
#pragma once

#include "fusion/Math.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace phasecast::io {

using Json = nlohmann::json;
// For writing: keys stay in the order written, so files read top-down as documented.
using OrderedJson = nlohmann::ordered_json;

// How deeply arrays and objects may nest in any JSON file phasecast reads (scenes, sessions,
// markups, poses, transform lists, transfer functions, cohort manifests, done.json and shard
// records): the deepest of our own formats nests 6 levels, and values nested deeper are
// hostile. The bound is checked while parsing, so that nothing after the parser (copies,
// merge_patch, dump, all recursive) ever sees a deeper value: 150 000 levels overflowed the
// stack there.
inline constexpr std::size_t MaxJsonDepth = 64;

// Parses text; a syntax error becomes InputError(file, "line L, column C", message), nesting
// deeper than MaxJsonDepth InputError(file, pointer, ...). Every JSON read goes through here.
Json parseJsonText(const std::string& text, const std::filesystem::path& file);

// A JSON pointer one level down: pointer + "/" + key, escaping '~' and '/' as RFC 6901 says.
std::string childPointer(const std::string& pointer, const std::string& key);
std::string childPointer(const std::string& pointer, std::size_t index);

// Values at a pointer; each throws InputError naming the pointer when the type is wrong.
[[noreturn]] void failAt(const std::filesystem::path& file, const std::string& pointer, const std::string& expected);
double jsonNumber(const Json& v, const std::filesystem::path& file, const std::string& pointer);
dvec3 jsonVec3(const Json& v, const std::filesystem::path& file, const std::string& pointer);
// A 4x4 matrix written as 4 rows of 4 numbers, rows top to bottom; must be affine (last row
// 0 0 0 1).
dmat4 jsonMatrix(const Json& v, const std::filesystem::path& file, const std::string& pointer);
const Json& jsonArray(const Json& v, const std::filesystem::path& file, const std::string& pointer);

// The writing side of jsonVec3 / jsonMatrix.
OrderedJson toJson(const dvec3& v);
OrderedJson matrixToJson(const dmat4& m);

// Indented text, 2 spaces, with arrays of numbers on one line and matrices one row per line;
// numbers keep the digits that read back to the same double.
std::string prettyJson(const OrderedJson& value);

// One JSON object being read: typed getters with defaults, and a check that no key was left
// unread (a misspelt "opactiy" is an error, not a silently ignored setting).
class JsonObject {
public:
    JsonObject(const Json& value, std::filesystem::path file, std::string pointer);

    bool has(const std::string& key) const;
    const Json* find(const std::string& key);  // marks the key as read; nullptr when absent
    const Json& require(const std::string& key);
    std::string pointer(const std::string& key) const { return childPointer(pointer_, key); }
    const std::string& pointer() const { return pointer_; }
    const std::filesystem::path& file() const { return file_; }

    double number(const std::string& key, double fallback);
    // A number in [lo, hi] (or (lo, hi] when loOpen); `expected` describes it for the error.
    double numberIn(const std::string& key, double fallback, double lo, double hi, bool loOpen = false);
    long long integer(const std::string& key, long long fallback, long long lo, long long hi);
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key, const std::string& fallback);
    std::string requireString(const std::string& key);
    // One of `names`; the error lists them.
    std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& names);
    dvec3 vec3(const std::string& key, const dvec3& fallback);
    std::vector<double> numbers(const std::string& key);  // absent: empty
    JsonObject object(const std::string& key);            // required
    std::optional<JsonObject> optionalObject(const std::string& key);

    // Throws for any key not read through this object.
    void rejectUnknownKeys() const;
    [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

private:
    const Json* value_;
    std::filesystem::path file_;
    std::string pointer_;
    std::set<std::string> read_;
};

}  // namespace phasecast::io
