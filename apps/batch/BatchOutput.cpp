#include "batch/BatchOutput.h"

#include "io/output/OutputFile.h"
#include "io/InputError.h"

#include <ctime>
#include <fstream>
#include <sstream>

namespace phasecast::app::batch {

void writeJsonFile(const std::filesystem::path& file, const nlohmann::ordered_json& value) {
    const std::string text = value.dump(2) + "\n";
    // The batch's own records (done.json, shard records, the summary): replaced as a whole.
    io::writeOutputFile(file, io::Overwrite::Yes, text);
}

std::optional<nlohmann::json> readJsonFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream ss;
    ss << in.rdbuf();
    auto j = nlohmann::json::parse(ss.str(), nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
}

std::string utcTimestamp() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

}  // namespace phasecast::app::batch
