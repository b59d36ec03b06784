#include "io/scene/TransferFunctionFile.h"

#include "io/InputError.h"

#include <fstream>
#include <sstream>

namespace phasecast::io {

namespace fs = std::filesystem;
using namespace fusion;

std::vector<ControlPoint> readControlPoints(JsonObject& owner, const std::string& key) {
    const Json& points = jsonArray(owner.require(key), owner.file(), owner.pointer(key));
    std::vector<ControlPoint> out;
    for (std::size_t i = 0; i < points.size(); ++i) {
        JsonObject p(points[i], owner.file(), childPointer(owner.pointer(key), i));
        ControlPoint cp;
        cp.value = jsonNumber(p.require("value"), p.file(), p.pointer("value"));
        const Json& rgba = p.require("rgba");
        if (!rgba.is_array() || rgba.size() != 4) p.fail("rgba", "expected [r, g, b, opacity], each in [0,1]");
        for (int c = 0; c < 4; ++c) {
            cp.rgba[c] = jsonNumber(rgba[c], p.file(), childPointer(p.pointer("rgba"), std::size_t(c)));
            if (!(cp.rgba[c] >= 0.0 && cp.rgba[c] <= 1.0))
                failAt(p.file(), childPointer(p.pointer("rgba"), std::size_t(c)), "expected a number in [0,1]");
        }
        if (!out.empty() && cp.value < out.back().value) p.fail("value", "expected control points in ascending order of value");
        p.rejectUnknownKeys();
        out.push_back(cp);
    }
    if (out.size() < 2) owner.fail(key, "expected at least two control points");
    if (!(out.back().value > out.front().value)) owner.fail(key, "expected a non-empty value range");
    return out;
}

TransferFunction readTransferFunctionFile(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw InputError(file, "", "no such file (a transfer-function .json expected)");
    if (fs::file_size(file, ec) > (4u << 20)) throw InputError(file, "", "too large for a transfer-function file (over 4 MiB)");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    const Json json = parseJsonText(text.str(), file);
    JsonObject root(json, file, "");
    const std::string format = root.string("format", TransferFunctionFormatName);
    if (format != TransferFunctionFormatName)
        root.fail("format", std::string("expected \"") + TransferFunctionFormatName + "\", found \"" + format + "\"");
    root.integer("version", TransferFunctionFormatVersion, 1, TransferFunctionFormatVersion);
    TransferFunction tf;
    tf.points = readControlPoints(root, "points");
    tf.unitDistanceMm = root.numberIn("unitDistanceMm", tf.unitDistanceMm, 0.0, 1e6, true);
    root.rejectUnknownKeys();
    return tf;
}

std::string transferFunctionToJsonText(const TransferFunction& tf) {
    OrderedJson root = OrderedJson::object();
    root["format"] = TransferFunctionFormatName;
    root["version"] = TransferFunctionFormatVersion;
    OrderedJson points = OrderedJson::array();
    for (const ControlPoint& p : tf.points) points.push_back({{"value", p.value}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
    root["points"] = points;
    root["unitDistanceMm"] = tf.unitDistanceMm;
    return prettyJson(root);
}

void writeTransferFunctionFile(const TransferFunction& tf, const fs::path& file, Overwrite overwrite) {
    const std::string text = transferFunctionToJsonText(tf);
    writeOutputFile(file, overwrite, text);
}

}  // namespace phasecast::io
