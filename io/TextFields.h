// Strict parsing of the numbers and words in text headers (MetaImage, NRRD, ITK transforms,
// matrix files): locale-independent, every token must be a finite number, and every failure
// is an InputError naming the file and the field.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phasecast::io {

std::string trimmed(std::string_view text);
std::string lowercase(std::string_view text);
bool endsWith(std::string_view text, std::string_view suffix);
bool startsWith(std::string_view text, std::string_view prefix);
// Splits on spaces, tabs, commas and the given extra separators; empty tokens dropped.
std::vector<std::string> tokens(std::string_view text, std::string_view extraSeparators = "");

// All numbers in `text` (separated by spaces, tabs or commas); throws when a token is not a
// finite number. With `count` >= 0, exactly that many are required.
std::vector<double> parseNumbers(std::string_view text, const std::filesystem::path& file,
                                 const std::string& field, int count = -1);
double parseNumber(std::string_view text, const std::filesystem::path& file, const std::string& field);
// A whole number in [lo, hi].
long long parseInteger(std::string_view text, const std::filesystem::path& file, const std::string& field,
                       long long lo, long long hi);

}  // namespace phasecast::io
