#include "batch/DoneRecord.h"

#include "batch/BatchOutput.h"

#include "io/InputError.h"

#include "batch/ItemFolder.h"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace phasecast::app::batch {

namespace fs = std::filesystem;

const char* phasecastVersion() { return PHASECAST_VERSION; }

std::string sha256Descriptor(int fd, const fs::path& file) {
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
    if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) throw std::runtime_error("OpenSSL: no SHA-256");
    std::array<char, 1 << 16> buf;
    for (;;) {
        const ssize_t n = ::read(fd, buf.data(), buf.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw io::InputError(file, "", std::string("read error while hashing: ") + std::strerror(errno));
        if (n == 0) break;
        EVP_DigestUpdate(ctx.get(), buf.data(), std::size_t(n));
    }
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest;
    unsigned int length = 0;
    EVP_DigestFinal_ex(ctx.get(), digest.data(), &length);
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned i = 0; i < length; ++i) {
        out += hex[digest[i] >> 4];
        out += hex[digest[i] & 15];
    }
    return out;
}

std::string sha256File(const fs::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw io::InputError(file, "", "cannot open to hash");
    try {
        std::string hash = sha256Descriptor(fd, file);
        ::close(fd);
        return hash;
    } catch (...) {
        ::close(fd);
        throw;
    }
}

std::optional<FileStamp> stampOf(const fs::path& file) {
    // stat() rather than fs::last_write_time: its clock's epoch is the library's choice, and
    // done.json should read as Unix time.
    struct ::stat st {};
    if (::stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    FileStamp s;
    s.path = file;
    s.size = std::uintmax_t(st.st_size);
    s.mtimeNs = std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    return s;
}

std::vector<FileStamp> inputStamps(const CohortItem& item, const fusion::Scene& scene) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_directory(item.input, ec)) {
        for (const auto& e : fs::recursive_directory_iterator(item.input, ec))
            if (e.is_regular_file(ec)) files.push_back(e.path());
    } else {
        files.push_back(item.input);
        const fs::path info = item.input.parent_path() / "Info.cfg";
        if (fs::is_regular_file(info, ec)) files.push_back(info);
    }
    for (const auto& v : scene.volumes)
        if (!v.source.empty()) files.emplace_back(v.source);
    for (const auto& p : scene.planes) {
        if (!p.source.empty()) files.emplace_back(p.source);
        if (!p.tracking.calibration.empty()) files.emplace_back(p.tracking.calibration);
    }
    for (auto& f : files) f = f.lexically_normal();
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    std::vector<FileStamp> out;
    for (const auto& f : files)
        if (auto s = stampOf(f)) out.push_back(*s);  // a source folder (DICOM series) is covered by its files
    return out;
}

namespace {
std::vector<fs::path> outputsIn(const fs::path& itemDir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(itemDir))
        if (e.is_regular_file() && e.path().filename() != "done.json") out.push_back(fs::relative(e.path(), itemDir));
    std::sort(out.begin(), out.end());
    return out;
}

nlohmann::ordered_json stampJson(const FileStamp& s) {
    return {{"path", s.path.string()}, {"size", s.size}, {"mtime_ns", s.mtimeNs}};
}
}  // namespace

nlohmann::ordered_json makeDoneRecord(const CohortItem& item, const std::vector<FileStamp>& inputs, const fs::path& itemDir,
                                      const RenderProvenance& p) {
    nlohmann::ordered_json j;
    j["item"] = item.id;
    j["phasecast"] = phasecastVersion();
    j["settings"] = item.settings();
    j["inputs"] = nlohmann::ordered_json::array();
    for (const auto& s : inputs) j["inputs"].push_back(stampJson(s));
    j["gl"] = {{"renderer", p.renderer}, {"version", p.glVersion}, {"context", p.context}};
    j["outputs"] = nlohmann::ordered_json::array();
    for (const auto& rel : outputsIn(itemDir)) {
        const fs::path file = itemDir / rel;
        j["outputs"].push_back({{"path", rel.generic_string()}, {"size", fs::file_size(file)}, {"sha256", sha256File(file)}});
    }
    j["seconds"] = {{"load", p.loadSeconds}, {"upload", p.uploadSeconds}, {"render", p.renderSeconds}};
    j["finished"] = utcTimestamp();
    return j;
}

namespace {
// A record's input path: absolute and normal, as inputStamps writes them (no ".." to climb with).
bool isRecordedInputPath(const std::string& path) {
    const fs::path p(path);
    if (!p.is_absolute() || path.find('\0') != std::string::npos) return false;
    for (const auto& part : p)
        if (part == "..") return false;
    return true;
}

// Every path of the record checked before anything is opened or stat'ed: a forged record must
// not make batch read, hash or even look at a file outside the item's folder and its inputs.
std::optional<std::string> whyRecordIsMalformed(const nlohmann::json& record) {
    for (const auto& in : record.at("inputs"))
        if (!isRecordedInputPath(in.at("path").get<std::string>()))
            return "done.json lists the input " + in.at("path").dump() + ", which is not an absolute path without '..'";
    for (const auto& out : record.at("outputs"))
        if (!isPathBelowFolder(out.at("path").get<std::string>()))
            return "done.json lists the output " + out.at("path").dump() + ", which is not a path below the item's folder";
    return std::nullopt;
}

std::optional<std::string> whyOutputDiffers(const fs::path& itemDir, const nlohmann::json& out) {
    const std::string rel = out.at("path").get<std::string>();
    const int fd = openBelow(itemDir, rel);
    if (fd < 0) return "output " + rel + (errno == ENOENT ? " is missing" : " is not a regular file below the item's folder");
    struct ::stat st {};
    const bool sameSize = ::fstat(fd, &st) == 0 && std::uintmax_t(st.st_size) == out.at("size").get<std::uintmax_t>();
    const std::string hash = sameSize ? sha256Descriptor(fd, itemDir / rel) : "";
    ::close(fd);
    if (!sameSize) return "output " + fs::path(rel).filename().string() + " has another size";
    if (hash != out.at("sha256").get<std::string>()) return "output " + fs::path(rel).filename().string() + " does not match its SHA-256";
    return std::nullopt;
}
}  // namespace

std::optional<std::string> whyNotDone(const CohortItem& item, const fs::path& itemDir) {
    const auto record = readJsonFile(itemDir / "done.json");
    if (!record) return "no finished record (done.json)";
    try {
        if (record->at("item") != item.id) return "done.json belongs to another item";
        if (record->contains("updating")) return "an update of its folder was interrupted";
        if (record->at("phasecast") != phasecastVersion()) return "rendered by phasecast " + record->at("phasecast").dump();
        if (nlohmann::json(item.settings()) != record->at("settings")) return "the item's settings changed";
        if (const auto why = whyRecordIsMalformed(*record)) return why;
        bool mainInput = false;
        for (const auto& in : record->at("inputs")) {
            const fs::path path = in.at("path").get<std::string>();
            const fs::path input = item.input.lexically_normal();
            mainInput |= path == input || std::mismatch(input.begin(), input.end(), path.begin(), path.end()).first == input.end();
            const auto now = stampOf(path);
            if (!now) return "input " + path.string() + " is gone";
            if (now->size != in.at("size").get<std::uintmax_t>() || now->mtimeNs != in.at("mtime_ns").get<std::int64_t>())
                return "input " + path.string() + " changed";
        }
        if (!mainInput) return "done.json does not list the item's input";
        if (record->at("outputs").empty()) return "done.json lists no output";
        // Files the record does not list are the user's (notes beside the pictures): not ours to judge.
        for (const auto& out : record->at("outputs"))
            if (const auto why = whyOutputDiffers(itemDir, out)) return why;
    } catch (const std::exception& e) {
        return std::string("done.json is malformed: ") + e.what();
    }
    return std::nullopt;
}

}  // namespace phasecast::app::batch
