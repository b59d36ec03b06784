#include "batch/CsvTable.h"

#include "io/InputError.h"
#include "io/TextFields.h"

#include <set>
#include <string_view>

namespace phasecast::app::batch {

namespace {
// Splits the text into records of raw fields, honouring quotes across line breaks.
std::vector<std::pair<int, std::vector<std::string>>> records(const std::string& text, const std::filesystem::path& file) {
    std::vector<std::pair<int, std::vector<std::string>>> out;
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false, fieldWasQuoted = false, any = false;
    int line = 1, recordLine = 1;
    const auto endRecord = [&] {
        fields.push_back(fieldWasQuoted ? field : io::trimmed(field));
        const bool blank = fields.size() == 1 && fields[0].empty() && !fieldWasQuoted;
        if (!blank) out.emplace_back(recordLine, std::move(fields));
        fields.clear();
        field.clear();
        fieldWasQuoted = false;
        any = false;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                if (c == '\n') ++line;
                field += c;
            }
            continue;
        }
        if (!any) recordLine = line;
        any = true;
        if (c == '"' && io::trimmed(field).empty()) {
            quoted = fieldWasQuoted = true;
            field.clear();
        } else if (c == ',') {
            fields.push_back(fieldWasQuoted ? field : io::trimmed(field));
            field.clear();
            fieldWasQuoted = false;
        } else if (c == '\n') {
            endRecord();
            ++line;
        } else if (c != '\r') {
            field += c;
        }
    }
    if (quoted) throw io::InputError(file, "line " + std::to_string(recordLine), "a quoted field is never closed");
    if (any) endRecord();
    return out;
}
}  // namespace

CsvTable parseCsv(const std::string& text, const std::filesystem::path& file) {
    // A spreadsheet saving "CSV UTF-8" (Excel, LibreOffice) starts the file with a byte-order mark.
    const std::string_view bom = "\xEF\xBB\xBF";
    auto recs = records(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text, file);
    if (recs.empty()) throw io::InputError(file, "", "empty CSV: expected a header row of column names");
    CsvTable t;
    t.columns = recs[0].second;
    std::set<std::string> seen;
    for (const auto& c : t.columns) {
        if (c.empty()) throw io::InputError(file, "line " + std::to_string(recs[0].first), "a column without a name");
        if (!seen.insert(c).second) throw io::InputError(file, "line " + std::to_string(recs[0].first), "column '" + c + "' appears twice");
    }
    for (std::size_t r = 1; r < recs.size(); ++r) {
        auto& fields = recs[r].second;
        if (fields.size() > t.columns.size())
            throw io::InputError(file, "line " + std::to_string(recs[r].first),
                                 std::to_string(fields.size()) + " fields but the header names " + std::to_string(t.columns.size()) +
                                     " columns (quote a field that holds a comma)");
        fields.resize(t.columns.size());
        t.rows.push_back(std::move(fields));
        t.rowLines.push_back(recs[r].first);
    }
    return t;
}

}  // namespace phasecast::app::batch
