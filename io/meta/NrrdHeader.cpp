#include "io/meta/NrrdHeader.h"

#include "io/InputError.h"
#include "io/TextFields.h"

#include <algorithm>
#include <fstream>
#include <map>

namespace phasecast::io {

const std::string* NrrdHeader::field(std::string_view name) const {
    for (const auto& [k, v] : fields)
        if (k == name) return &v;
    return nullptr;
}

const std::string* NrrdHeader::keyValue(std::string_view key) const {
    for (const auto& [k, v] : keyValues)
        if (k == key) return &v;
    return nullptr;
}

NrrdHeader parseNrrdHeader(std::string_view text, const std::filesystem::path& file) {
    if (text.size() < 8 || text.substr(0, 7) != "NRRD000" || text[7] < '1' || text[7] > '5')
        throw InputError(file, "magic", "expected NRRD0001 to NRRD0005 (not a NRRD file)");
    NrrdHeader h;
    std::size_t pos = text.find('\n');
    if (pos == std::string_view::npos) throw InputError(file, "magic", "the header has no line after the magic");
    ++pos;
    int lineNumber = 1;
    while (pos < text.size()) {
        ++lineNumber;
        std::size_t end = text.find('\n', pos);
        const bool last = end == std::string_view::npos;
        if (last) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = last ? end : end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) {
            h.endsWithBlankLine = true;
            h.dataOffset = pos;
            return h;
        }
        if (line.find('\0') != std::string_view::npos)
            throw InputError(file, "line " + std::to_string(lineNumber), "binary data inside the text header");
        if (line.front() == '#') continue;
        const auto kv = line.find(":=");
        const auto fd = line.find(": ");
        if (kv != std::string_view::npos && (fd == std::string_view::npos || kv < fd)) {
            h.keyValues.emplace_back(std::string(line.substr(0, kv)), std::string(line.substr(kv + 2)));
        } else if (fd != std::string_view::npos && fd > 0) {
            h.fields.emplace_back(lowercase(trimmed(line.substr(0, fd))), trimmed(line.substr(fd + 2)));
        } else {
            throw InputError(file, "line " + std::to_string(lineNumber),
                             "expected 'field: value' or 'key:=value', found '" + std::string(line.substr(0, 60)) + "'");
        }
    }
    h.dataOffset = text.size();
    return h;
}

NrrdHeader readNrrdHeader(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open");
    std::string text;
    std::vector<char> chunk(1 << 16);
    while (text.size() < MaxNrrdHeaderBytes) {
        in.read(chunk.data(), std::streamsize(chunk.size()));
        const std::streamsize n = in.gcount();
        if (n <= 0) break;
        const std::size_t before = text.size();
        text.append(chunk.data(), std::size_t(n));
        const std::size_t from = before >= 2 ? before - 2 : 0;
        if (text.find("\n\n", from) != std::string::npos || text.find("\n\r\n", from) != std::string::npos) break;
    }
    return parseNrrdHeader(text, file);
}

namespace {

StoredType storedTypeOf(const std::string& name, const std::filesystem::path& file) {
    static const std::map<std::string, StoredType> types = {
        {"uchar", StoredType::UInt8}, {"unsigned char", StoredType::UInt8}, {"uint8", StoredType::UInt8}, {"uint8_t", StoredType::UInt8},
        {"signed char", StoredType::Int8}, {"int8", StoredType::Int8}, {"int8_t", StoredType::Int8},
        {"short", StoredType::Int16}, {"short int", StoredType::Int16}, {"signed short", StoredType::Int16},
        {"signed short int", StoredType::Int16}, {"int16", StoredType::Int16}, {"int16_t", StoredType::Int16},
        {"ushort", StoredType::UInt16}, {"unsigned short", StoredType::UInt16}, {"unsigned short int", StoredType::UInt16},
        {"uint16", StoredType::UInt16}, {"uint16_t", StoredType::UInt16},
        {"int", StoredType::Int32}, {"signed int", StoredType::Int32}, {"int32", StoredType::Int32}, {"int32_t", StoredType::Int32},
        {"uint", StoredType::UInt32}, {"unsigned int", StoredType::UInt32}, {"uint32", StoredType::UInt32}, {"uint32_t", StoredType::UInt32},
        {"longlong", StoredType::Int64}, {"long long", StoredType::Int64}, {"long long int", StoredType::Int64},
        {"signed long long", StoredType::Int64}, {"signed long long int", StoredType::Int64}, {"int64", StoredType::Int64}, {"int64_t", StoredType::Int64},
        {"ulonglong", StoredType::UInt64}, {"unsigned long long", StoredType::UInt64}, {"unsigned long long int", StoredType::UInt64},
        {"uint64", StoredType::UInt64}, {"uint64_t", StoredType::UInt64},
        {"float", StoredType::Float32}, {"double", StoredType::Float64},
    };
    const auto it = types.find(lowercase(name));
    if (it == types.end()) throw InputError(file, "type", "unsupported sample type '" + name.substr(0, 40) + "'");
    return it->second;
}

// "(1,0,0) none (0,0.5,0)" -> one optional vector per axis.
std::vector<std::optional<dvec3>> parseVectors(const std::string& text, int spaceDims, const std::filesystem::path& file,
                                               const std::string& field) {
    std::vector<std::optional<dvec3>> out;
    std::size_t i = 0;
    while (i < text.size()) {
        if (text[i] == ' ' || text[i] == '\t') { ++i; continue; }
        if (text[i] == '(') {
            const std::size_t close = text.find(')', i);
            if (close == std::string::npos) throw InputError(file, field, "a vector's ')' is missing");
            const auto v = parseNumbers(std::string_view(text).substr(i + 1, close - i - 1), file, field, spaceDims);
            dvec3 d(0.0);
            for (int c = 0; c < spaceDims; ++c) d[c] = v[std::size_t(c)];
            out.emplace_back(d);
            i = close + 1;
        } else if (text.compare(i, 4, "none") == 0) {
            out.emplace_back(std::nullopt);
            i += 4;
        } else {
            throw InputError(file, field, "expected '(x,y,z)' or 'none', found '" + text.substr(i, 20) + "'");
        }
        if (out.size() > 16) throw InputError(file, field, "too many vectors");
    }
    return out;
}

bool isComponentKind(const std::string& k) {
    return k == "rgb-color" || k == "rgba-color" || k == "3-color" || k == "4-color" || k == "vector" ||
           k == "3-vector" || k == "4-vector" || k == "scalar";
}
bool isFrameKind(const std::string& k) { return k == "list" || k == "time" || k == "point"; }

}  // namespace

NrrdLayout decodeNrrdHeader(const NrrdHeader& h, const std::filesystem::path& file) {
    NrrdLayout L;
    const auto need = [&](const char* name) -> const std::string& {
        const std::string* v = h.field(name);
        if (!v) throw InputError(file, name, "missing");
        return *v;
    };
    L.type = storedTypeOf(need("type"), file);
    const int dimension = int(parseInteger(need("dimension"), file, "dimension", 1, 16));
    if (dimension < 2 || dimension > 5) throw InputError(file, "dimension", "expected 2 to 5 axes, found " + std::to_string(dimension));
    for (double s : parseNumbers(need("sizes"), file, "sizes", dimension)) {
        if (s < 1 || s != double(std::uint64_t(s)) || s > 1e12) throw InputError(file, "sizes", "every size must be a whole number of at least 1");
        L.sizes.push_back(std::uint64_t(s));
    }
    L.kinds.assign(std::size_t(dimension), "");
    if (const std::string* k = h.field("kinds")) {
        const auto t = tokens(lowercase(*k));
        if (int(t.size()) != dimension) throw InputError(file, "kinds", "expected one kind per axis (" + std::to_string(dimension) + ")");
        L.kinds = t;
    }

    // Space: the named space decides how vectors convert to LPS.
    dvec3 toLps(1.0, 1.0, 1.0);
    int spaceDims = 0;
    if (const std::string* space = h.field("space")) {
        const std::string s = lowercase(*space);
        if (s == "left-posterior-superior" || s == "lps") toLps = dvec3(1, 1, 1);
        else if (s == "right-anterior-superior" || s == "ras") toLps = dvec3(-1, -1, 1);
        else if (s == "left-anterior-superior" || s == "las") toLps = dvec3(1, -1, 1);
        else throw InputError(file, "space", "unsupported space '" + space->substr(0, 40) + "' (expected LPS, RAS or LAS)");
        spaceDims = 3;
    } else if (const std::string* sd = h.field("space dimension")) {
        spaceDims = int(parseInteger(*sd, file, "space dimension", 2, 3));  // no named space: taken as LPS
    }

    std::vector<std::optional<dvec3>> directions;
    if (spaceDims > 0) {
        const std::string* sdirs = h.field("space directions");
        if (!sdirs) throw InputError(file, "space directions", "missing (required with 'space')");
        directions = parseVectors(*sdirs, spaceDims, file, "space directions");
        if (int(directions.size()) != dimension) throw InputError(file, "space directions", "expected one entry per axis (" + std::to_string(dimension) + ")");
        if (const std::string* so = h.field("space origin")) {
            const auto v = parseVectors(*so, spaceDims, file, "space origin");
            if (v.size() != 1 || !v[0]) throw InputError(file, "space origin", "expected one vector '(x,y,z)'");
            L.origin = *v[0] * toLps;
        }
        for (int a = 0; a < dimension; ++a)
            if (directions[std::size_t(a)]) {
                L.spatialAxes.push_back(a);
                L.axisSteps.push_back(*directions[std::size_t(a)] * toLps);
            }
    } else {
        // No space: axes of kind domain/space (or unspecified) are spatial, with "spacings".
        std::vector<double> spacings(std::size_t(dimension), 1.0);
        if (const std::string* sp = h.field("spacings")) {
            const auto t = tokens(*sp);
            if (int(t.size()) != dimension) throw InputError(file, "spacings", "expected one per axis");
            for (int a = 0; a < dimension; ++a)
                spacings[std::size_t(a)] = lowercase(t[std::size_t(a)]) == "nan" ? 1.0 : parseNumber(t[std::size_t(a)], file, "spacings");
        }
        for (int a = 0; a < dimension; ++a) {
            const std::string& k = L.kinds[std::size_t(a)];
            if ((k.empty() || k == "domain" || k == "space") && L.spatialAxes.size() < 3) {
                dvec3 step(0.0);
                step[int(L.spatialAxes.size())] = spacings[std::size_t(a)];
                L.spatialAxes.push_back(a);
                L.axisSteps.push_back(step);
            }
        }
    }
    if (L.spatialAxes.size() < 2 || L.spatialAxes.size() > 3)
        throw InputError(file, spaceDims > 0 ? "space directions" : "kinds", "expected 2 or 3 spatial axes, found " + std::to_string(L.spatialAxes.size()));
    for (int a = 0; a < dimension; ++a) {
        if (std::find(L.spatialAxes.begin(), L.spatialAxes.end(), a) != L.spatialAxes.end()) continue;
        const std::string& k = L.kinds[std::size_t(a)];
        if (isComponentKind(k) && L.componentAxis < 0) L.componentAxis = a;
        else if ((isFrameKind(k) || k.empty() || k == "domain") && L.frameAxis < 0) L.frameAxis = a;
        else throw InputError(file, "kinds", "axis " + std::to_string(a) + " of kind '" + k + "' is neither space, colour nor a list of frames");
    }
    if (L.componentAxis >= 0) {
        const auto n = L.sizes[std::size_t(L.componentAxis)];
        if (n == 2 || n > 4 || (n > 1 && L.type != StoredType::UInt8))
            throw InputError(file, "sizes", "a colour axis must hold 1 value, or 3/4 of uchar (RGB/RGBA)");
    }

    const std::string enc = lowercase(need("encoding"));
    if (enc == "raw") L.compression = Compression::None;
    else if (enc == "gzip" || enc == "gz") L.compression = Compression::Deflate;
    else throw InputError(file, "encoding", "unsupported encoding '" + enc.substr(0, 20) + "' (expected raw or gzip)");
    if (const std::string* e = h.field("endian")) {
        const std::string v = lowercase(*e);
        if (v != "little" && v != "big") throw InputError(file, "endian", "expected little or big");
        L.bigEndian = v == "big";
    }
    if (const std::string* ls = h.field("line skip"); ls && parseInteger(*ls, file, "line skip", 0, 1 << 30) != 0)
        throw InputError(file, "line skip", "only 0 is supported");
    if (const std::string* bs = h.field("byte skip")) {
        L.byteSkip = parseInteger(*bs, file, "byte skip", -1, 1ll << 50);
        if (L.compression != Compression::None && L.byteSkip != 0) throw InputError(file, "byte skip", "only 0 is supported with gzip");
    }
    const std::string* df = h.field("data file");
    if (!df) df = h.field("datafile");
    if (df) {
        const auto t = tokens(*df, "");
        if (t.size() != 1 || lowercase(t[0]) == "list" || df->find('%') != std::string::npos)
            throw InputError(file, "data file", "only a single data file is supported");
        L.dataFile = file.parent_path() / *df;
    } else if (!h.endsWithBlankLine) {
        throw InputError(file, "data file", "missing: the header neither ends with a blank line nor names a data file");
    }
    L.dataBytes = checkedImageBytes(L.sizes, storedTypeSize(L.type), file, "sizes");
    return L;
}

}  // namespace phasecast::io
