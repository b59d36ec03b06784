#include "batch/Cohort.h"

#include "batch/CsvTable.h"

#include "Options.h"

#include "io/InputError.h"
#include "io/JsonFields.h"
#include "io/TextFields.h"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace phasecast::app::batch {

namespace fs = std::filesystem;
using io::Json;
using io::JsonObject;

nlohmann::ordered_json CohortItem::settings() const {
    nlohmann::ordered_json j;
    j["input"] = input.string();
    j["phases"] = phases;
    j["size"] = std::to_string(size.x) + "x" + std::to_string(size.y);
    j["view"] = view;
    j["layout"] = layout;
    j["views"] = views;
    j["annotations"] = annotations;
    j["jitter"] = jitter ? nlohmann::ordered_json(*jitter) : nlohmann::ordered_json(nullptr);
    if (movie) j["movie"] = {{"cycles", movie->cycles}, {"fps", movie->fps}, {"format", movie->format}};
    else j["movie"] = nullptr;
    return j;
}

namespace {

// A manifest of 100 000 items is a few MiB: far more is not a manifest.
constexpr std::uintmax_t MaxManifestBytes = 256u << 20;

std::string readText(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw io::InputError(file, "", "the cohort manifest is not a readable file");
    if (fs::file_size(file, ec) > MaxManifestBytes) throw io::InputError(file, "", "larger than 256 MiB: not a cohort manifest");
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    if (!in && !in.eof()) throw io::InputError(file, "", "cannot read");
    return ss.str();
}

// The item's name for its output folder, when the manifest gives none: the file name without
// its extensions (patient001_4d.nii.gz -> patient001_4d), or the folder's name.
std::string idFromInput(const fs::path& input) {
    fs::path p = input.lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    std::string name = p.filename().string();
    if (io::endsWith(io::lowercase(name), ".gz")) name.resize(name.size() - 3);
    const auto dot = name.rfind('.');
    if (dot != std::string::npos && dot > 0) name.resize(dot);
    return name;
}

std::vector<std::string> viewList(const Json& v, JsonObject& o) {
    std::vector<std::string> out;
    if (v.is_string()) {
        for (auto& t : io::tokens(v.get<std::string>(), ";")) out.push_back(t);
    } else if (v.is_array()) {
        for (const auto& e : v) {
            if (!e.is_string()) o.fail("views", "an array of view names, e.g. [\"3d\", \"axial\"]");
            out.push_back(e.get<std::string>());
        }
    } else {
        o.fail("views", "an array of view names or a comma list");
    }
    return out;
}

std::optional<MovieSettings> movieSettings(const Json* v, JsonObject& o) {
    if (!v || v->is_null() || (v->is_boolean() && !v->get<bool>())) return std::nullopt;
    MovieSettings m;
    if (v->is_boolean()) return m;
    if (!v->is_object()) o.fail("movie", "false, true or an object {\"cycles\", \"fps\", \"format\"}");
    JsonObject mo(*v, o.file(), o.pointer("movie"));
    m.cycles = mo.numberIn("cycles", m.cycles, 0.0, 1000.0, true);
    m.fps = mo.numberIn("fps", m.fps, 1.0, 240.0);
    m.format = mo.choice("format", m.format, {"mp4", "avi"});
    mo.rejectUnknownKeys();
    return m;
}

// One item (or the defaults) from its JSON object; relative inputs resolve against baseDir.
CohortItem parseItem(const Json& value, const fs::path& file, const std::string& pointer, const fs::path& baseDir,
                     bool isDefaults) {
    if (!value.is_object()) io::failAt(file, pointer, "an object");
    JsonObject o(value, file, pointer);
    CohortItem item;
    if (!isDefaults) {
        const std::string input = o.requireString("input");
        if (input.empty()) o.fail("input", "a file or folder name");
        item.input = fs::path(input).is_absolute() ? fs::path(input) : (baseDir / input).lexically_normal();
        item.id = o.string("id", idFromInput(input));
        static const std::regex idPattern("[A-Za-z0-9][A-Za-z0-9._-]{0,127}");
        if (!std::regex_match(item.id, idPattern))
            o.fail("id", "letters, digits, '.', '_' or '-' (starting with a letter or digit, at most 128): it names the output folder; got '" + item.id + "'");
        if (item.id == "shards" || item.id == "summary.json")
            o.fail("id", "'" + item.id + "' is the batch's own record in the output folder; give the item another id");
    }
    if (const Json* p = o.find("phases")) {
        if (p->is_number_unsigned()) item.phases = std::to_string(p->get<unsigned long long>());
        else if (p->is_string()) item.phases = p->get<std::string>();
        else o.fail("phases", "a string: all, none, ed,es, 3, 0-9 or 0,5,10-12");
        if (item.phases != "none" && item.phases != "all") {
            try {  // the syntax now; frame numbers against each input when it is read
                checkPhasesSyntax(item.phases);
            } catch (const UsageError& e) {
                o.fail("phases", e.what());
            }
        }
    }
    try {
        item.size = parseSize(o.string("size", "256x256"));
    } catch (const UsageError& e) {
        o.fail("size", e.what());
    }
    item.view = o.choice("view", "", {"", "anterior", "posterior", "left", "right", "superior", "inferior"});
    item.layout = o.string("layout", "");
    if (const Json* v = o.find("views")) item.views = viewList(*v, o);
    try {
        checkLayoutNames(item.layout, item.views);
    } catch (const UsageError& e) {
        o.fail(item.views.empty() ? "layout" : "views", e.what());
    }
    item.annotations = o.boolean("annotations", true);
    if (const Json* j = o.find("jitter"); j && !j->is_null()) {
        if (!j->is_boolean()) o.fail("jitter", "true or false");
        item.jitter = j->get<bool>();
    }
    item.movie = movieSettings(o.find("movie"), o);
    if (!item.pictures() && !item.movie) o.fail("phases", "\"none\" needs a movie: the item would make nothing");
    o.rejectUnknownKeys();
    return item;
}

// A CSV cell as the JSON value of its field, so that CSV and JSON items go through one parser.
Json cellValue(const std::string& column, const std::string& cell, const fs::path& file, const std::string& where) {
    const std::string c = io::lowercase(cell);
    const auto boolean = [&]() -> Json {
        if (c == "true" || c == "yes" || c == "1") return true;
        if (c == "false" || c == "no" || c == "0") return false;
        throw io::InputError(file, where + ", " + column, "expected true/false (yes/no, 1/0); got '" + cell + "'");
    };
    if (column == "annotations" || column == "jitter" || column == "movie") return boolean();
    return Json(cell);  // strings; views as "3d;axial" (viewList splits them)
}

Json csvRowToJson(const CsvTable& t, std::size_t r, const fs::path& file) {
    const std::string where = "line " + std::to_string(t.rowLines[r]);
    Json item = Json::object();
    Json movie = Json::object();
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
        const std::string& column = t.columns[c];
        const std::string& cell = t.rows[r][c];
        if (cell.empty()) continue;  // the default
        if (column == "movie_cycles" || column == "movie_fps") {
            movie[column.substr(6)] = io::parseNumber(cell, file, where + ", " + column);
        } else if (column == "movie_format") {
            movie["format"] = cell;
        } else {
            item[column] = cellValue(column, cell, file, where);
        }
    }
    if (!movie.empty()) {
        if (item.contains("movie") && item["movie"] == false) item.erase("movie");
        else item["movie"] = movie;
    }
    return item;
}

void addItem(Cohort& cohort, std::set<std::string>& ids, const Json& defaults, const Json& raw, const fs::path& file,
             const std::string& pointer, const fs::path& baseDir) {
    Json merged = defaults;
    merged.merge_patch(raw);
    CohortItem item = parseItem(merged, file, pointer, baseDir, false);
    if (!ids.insert(item.id).second)
        throw io::InputError(file, io::childPointer(pointer, "id"), "item id '" + item.id + "' is used twice: each item needs its own output folder");
    cohort.items.push_back(std::move(item));
}

void readCsvItems(Cohort& cohort, std::set<std::string>& ids, const Json& defaults, const fs::path& csv) {
    const CsvTable t = parseCsv(readText(csv), csv);
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        addItem(cohort, ids, defaults, csvRowToJson(t, r, csv), csv, "line " + std::to_string(t.rowLines[r]),
                fs::absolute(csv).parent_path());
}

}  // namespace

Cohort readCohort(const fs::path& file) {
    Cohort cohort;
    cohort.file = file;
    std::set<std::string> ids;
    const fs::path base = fs::absolute(file).parent_path();  // inputs are recorded absolute in done.json
    if (io::lowercase(file.extension().string()) == ".csv") {
        readCsvItems(cohort, ids, Json::object(), file);
        if (cohort.items.empty()) throw io::InputError(file, "", "a header row but no item rows: the cohort has no items");
    } else {
        const Json doc = io::parseJsonText(readText(file), file);
        Json defaults = Json::object();
        const Json* items = &doc;
        if (doc.is_object()) {
            JsonObject top(doc, file, "");
            top.integer("version", 1, 1, 1);
            if (const Json* d = top.find("defaults")) {
                parseItem(*d, file, "/defaults", base, true);  // so that a bad default is named as one
                defaults = *d;
            }
            items = &top.require("items");
            top.rejectUnknownKeys();
        }
        if (items->is_string()) {
            const fs::path csv = fs::path(items->get<std::string>()).is_absolute() ? fs::path(items->get<std::string>())
                                                                                : base / items->get<std::string>();
            std::error_code ec;
            if (fs::equivalent(csv, file, ec))
                throw io::InputError(file, "/items", "names the manifest itself; expected the CSV file of the items");
            readCsvItems(cohort, ids, defaults, csv);
            if (cohort.items.empty()) throw io::InputError(csv, "", "a header row but no item rows: the cohort has no items");
        } else {
            const Json& list = io::jsonArray(*items, file, doc.is_object() ? "/items" : "");
            for (std::size_t i = 0; i < list.size(); ++i)
                addItem(cohort, ids, defaults, list[i], file, io::childPointer(doc.is_object() ? "/items" : "", i), base);
        }
    }
    if (cohort.items.empty()) throw io::InputError(file, "items", "the cohort has no items");
    return cohort;
}

}  // namespace phasecast::app::batch
