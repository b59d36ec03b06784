#include "io/meta/MetaHeader.h"

#include "io/InputError.h"
#include "io/TextFields.h"

#include <fstream>

namespace phasecast::io {

const std::string* MetaHeader::find(std::string_view key) const {
    const std::string k = lowercase(key);
    for (const auto& [name, value] : fields)
        if (name.size() == k.size() && lowercase(name) == k) return &value;
    return nullptr;
}

namespace {
// Position just past the ElementDataFile line, or npos.
std::size_t endOfHeader(std::string_view text) {
    std::size_t lineStart = 0;
    while (lineStart < text.size()) {
        std::size_t lineEnd = text.find('\n', lineStart);
        const std::string_view line = text.substr(lineStart, lineEnd == std::string_view::npos ? std::string_view::npos : lineEnd - lineStart);
        const auto eq = line.find('=');
        if (eq != std::string_view::npos && lowercase(trimmed(line.substr(0, eq))) == "elementdatafile")
            return lineEnd == std::string_view::npos ? text.size() : lineEnd + 1;
        if (lineEnd == std::string_view::npos) break;
        lineStart = lineEnd + 1;
    }
    return std::string_view::npos;
}
}  // namespace

MetaHeader parseMetaHeader(std::string_view text, const std::filesystem::path& file) {
    const std::size_t end = endOfHeader(text);
    if (end == std::string_view::npos)
        throw InputError(file, "ElementDataFile", "missing: the MetaImage header has no end (not a MetaImage file, or cut short)");
    MetaHeader header;
    header.dataOffset = end;
    std::size_t lineStart = 0;
    int lineNumber = 0;
    while (lineStart < end) {
        ++lineNumber;
        std::size_t lineEnd = text.find('\n', lineStart);
        if (lineEnd == std::string_view::npos || lineEnd > end) lineEnd = end;
        const std::string_view line = text.substr(lineStart, lineEnd - lineStart);
        lineStart = lineEnd + 1;
        if (line.find('\0') != std::string_view::npos)
            throw InputError(file, "line " + std::to_string(lineNumber), "binary data inside the text header");
        const std::string t = trimmed(line);
        if (t.empty()) continue;
        const auto eq = t.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(file, "line " + std::to_string(lineNumber), "expected 'Key = Value', found '" + t.substr(0, 60) + "'");
        header.fields.emplace_back(trimmed(std::string_view(t).substr(0, eq)), trimmed(std::string_view(t).substr(eq + 1)));
    }
    if (header.fields.empty() || header.fields.size() < 2)
        throw InputError(file, "NDims", "missing: not a MetaImage header");
    return header;
}

MetaHeader readMetaHeader(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open");
    std::string text;
    std::vector<char> chunk(1 << 16);
    while (text.size() < MaxMetaHeaderBytes) {
        in.read(chunk.data(), std::streamsize(chunk.size()));
        const std::streamsize n = in.gcount();
        if (n <= 0) break;
        const std::size_t before = text.size();
        text.append(chunk.data(), std::size_t(n));
        // Look for the end from the last line boundary before this chunk.
        const std::size_t from = text.rfind('\n', before == 0 ? 0 : before - 1);
        const std::size_t searchFrom = from == std::string::npos ? 0 : from + 1;
        // An ElementDataFile line cut by the chunk boundary is complete only at the end of the file.
        const std::size_t e = endOfHeader(std::string_view(text).substr(searchFrom));
        if (e != std::string_view::npos && (searchFrom + e < text.size() || !in)) break;
        if (text.find('\0', before) != std::string::npos && endOfHeader(text) == std::string_view::npos)
            throw InputError(file, "ElementDataFile", "missing: binary data before the end of the MetaImage header");
    }
    return parseMetaHeader(text, file);
}

}  // namespace phasecast::io
