// A CSV table as RFC 4180 writes it: comma-separated fields, double-quoted where they hold a
// comma, quote or line break ("" is a quote), CRLF or LF rows; the first row names the columns.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::app::batch {

struct CsvTable {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;  // each as long as columns
    std::vector<int> rowLines;                   // the line each row starts on (1-based), for errors
};

// Throws io::InputError for an unclosed quote, a row with more fields than columns, an empty
// or duplicate column name. Blank lines are skipped; short rows are padded with empty fields; a
// UTF-8 byte-order mark at the start (as spreadsheets write) is skipped.
CsvTable parseCsv(const std::string& text, const std::filesystem::path& file);

}  // namespace phasecast::app::batch
