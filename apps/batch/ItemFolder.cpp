#include "batch/ItemFolder.h"

#include "batch/BatchOutput.h"
#include "batch/DoneRecord.h"
#include "batch/ItemRunner.h"

#include "io/output/InputRegistry.h"
#include "io/output/OutputError.h"
#include "io/output/OutputFile.h"

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phasecast::app::batch {

namespace fs = std::filesystem;

bool isPathBelowFolder(const std::string& path) {
    if (path.empty() || path.front() == '/' || path.find_first_of(std::string("\\\0", 2)) != std::string::npos) return false;
    std::size_t start = 0;
    while (start <= path.size()) {
        std::size_t end = path.find('/', start);
        if (end == std::string::npos) end = path.size();
        const std::string part = path.substr(start, end - start);
        if (part.empty() || part == "." || part == "..") return false;
        start = end + 1;
    }
    return true;
}

int openBelow(const fs::path& folder, const std::string& relative) {
    if (!isPathBelowFolder(relative)) {
        errno = EINVAL;
        return -1;
    }
    int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    std::size_t start = 0;
    while (dir >= 0) {
        const std::size_t slash = relative.find('/', start);
        const std::string part = relative.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        const bool last = slash == std::string::npos;
        // O_NONBLOCK: opening a FIFO for reading must not wait for a writer.
        const int next = ::openat(dir, part.c_str(), last ? O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC
                                                         : O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        const int saved = errno;
        ::close(dir);
        errno = saved;
        if (next < 0 || !last) {
            dir = next;
            start = slash + 1;
            continue;
        }
        struct ::stat st {};
        if (::fstat(next, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(next);
            errno = EINVAL;
            return -1;
        }
        return next;
    }
    return -1;
}

std::optional<std::set<std::string>> recordedOutputs(const fs::path& itemDir, const std::string& id) {
    const auto record = readJsonFile(itemDir / "done.json");
    if (!record || !record->is_object() || record->value("item", nlohmann::json()) != id) return std::nullopt;
    const auto outputs = record->find("outputs");
    if (outputs == record->end() || !outputs->is_array()) return std::nullopt;
    std::set<std::string> out;
    for (const auto& o : *outputs) {
        if (!o.is_object() || !o.contains("path") || !o["path"].is_string()) return std::nullopt;
        const std::string path = o["path"].get<std::string>();
        if (!isPathBelowFolder(path) || path == "done.json") return std::nullopt;
        out.insert(path);
    }
    return out;
}

namespace {

bool isWithin(const fs::path& path, const fs::path& folder) {
    const fs::path p = fs::weakly_canonical(fs::absolute(path)), f = fs::weakly_canonical(fs::absolute(folder));
    const auto [fEnd, pEnd] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
    return fEnd == f.end();
}

std::string notOurs(const CohortItem& item) {
    return "exists and was not made by phasecast batch for item '" + item.id +
           "' (it holds no done.json of that item): batch never writes into a folder it did not make. Move it, choose "
           "another --out or another id, or pass --overwrite to add the item's files beside what it holds (batch then "
           "replaces only files it wrote)";
}

}  // namespace

void checkInputsOutsideOutputs(const CohortItem& item, const std::vector<fs::path>& inputs, const fs::path& outDir) {
    const fs::path itemDir = outDir / item.id;
    const std::vector<fs::path> written{itemDir, partialDir(outDir), outDir / "shards", outDir / "summary.json"};
    for (const fs::path& input : inputs) {
        for (const fs::path& w : written)
            if (isWithin(input, w))
                throw io::OutputError(w, "holds " + input.string() + ", an input of item '" + item.id +
                                             "': batch would write over its own input; choose another --out or another id");
        std::error_code ec;
        if (fs::is_directory(input, ec) && isWithin(itemDir, input))
            throw io::OutputError(itemDir, "lies inside " + input.string() + ", the input folder of item '" + item.id +
                                               "': its pictures would become inputs; choose an --out outside it");
    }
}

void checkItemFolder(const CohortItem& item, const fs::path& outDir, bool overwrite) {
    const fs::path itemDir = outDir / item.id;
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(itemDir, ec);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st)) throw io::OutputError(itemDir, "exists and is not a folder (a folder is never replaced, nor a link followed)");
    if (recordedOutputs(itemDir, item.id)) return;
    if (!overwrite) throw io::OutputError(itemDir, notOurs(item));
    if (fs::exists(fs::symlink_status(itemDir / "done.json", ec)))
        throw io::OutputError(itemDir / "done.json", "is not the record of item '" + item.id + "', and batch writes its record there: "
                                                     "left as it is, even with --overwrite");
}

namespace {

// Every regular file below `staging`, relative, generic.
std::vector<std::string> stagedFiles(const fs::path& staging) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(staging))
        if (e.is_regular_file()) out.push_back(fs::relative(e.path(), staging).generic_string());
    return out;
}

// Whether the file still has the size and SHA-256 that `record` lists for it: exactly what
// batch wrote, so that removing it loses nothing.
bool unchangedSinceRecorded(const fs::path& itemDir, const std::string& rel, const nlohmann::json& record) {
    for (const auto& o : record.value("outputs", nlohmann::json::array()))
        if (o.value("path", "") == rel) {
            const int fd = openBelow(itemDir, rel);
            if (fd < 0) return false;
            const std::string hash = sha256Descriptor(fd, itemDir / rel);
            ::close(fd);
            return o.value("sha256", "") == hash;
        }
    return false;
}

void renameInto(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    if (ec) throw io::systemOutputError(to.parent_path(), "cannot create the folder", ec.value());
    if (::rename(from.c_str(), to.c_str()) != 0) throw io::systemOutputError(to, "cannot move the finished output into place", errno);
}

// The interim record: the new outputs and the old ones not made again, marked as an update in
// progress (whyNotDone refuses it; recordedOutputs still owns every file it lists).
nlohmann::ordered_json interimRecord(const nlohmann::json& finished, const std::optional<nlohmann::json>& old) {
    nlohmann::ordered_json j;
    j["item"] = finished["item"];
    j["updating"] = true;
    j["outputs"] = finished["outputs"];
    std::set<std::string> listed;
    for (const auto& o : finished["outputs"]) listed.insert(o["path"].get<std::string>());
    if (old)
        for (const auto& o : old->value("outputs", nlohmann::json::array()))
            if (!listed.count(o.value("path", ""))) j["outputs"].push_back(nlohmann::ordered_json(o));
    return j;
}

}  // namespace

void publishItem(const fs::path& staging, const fs::path& itemDir, const std::string& id, bool overwrite) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(itemDir, ec))) {
        if (::rename(staging.c_str(), itemDir.c_str()) != 0) throw io::systemOutputError(itemDir, "cannot move the finished item into place", errno);
        return;
    }
    const auto owned = recordedOutputs(itemDir, id);
    if (!owned && !overwrite) throw io::OutputError(itemDir, "exists and is not this item's folder (no done.json of item '" + id + "')");
    const std::vector<std::string> files = stagedFiles(staging);
    // Every target first: a file batch did not write, a folder or a link is never replaced.
    for (const std::string& rel : files) {
        const fs::path target = itemDir / rel;
        for (fs::path folder = target.parent_path(); folder != itemDir && !folder.empty(); folder = folder.parent_path())
            if (const fs::file_status f = fs::symlink_status(folder, ec); fs::exists(f) && !fs::is_directory(f))
                throw io::OutputError(folder, "is not a folder (a link is never followed): left as it is");
        const fs::file_status st = fs::symlink_status(target, ec);
        if (rel == "done.json" || !fs::exists(st)) continue;
        if (!owned || !owned->count(rel))
            throw io::OutputError(target, "exists and is not a file this item wrote (its done.json does not list it): left as it is");
        if (!fs::is_regular_file(st)) throw io::OutputError(target, "is not a regular file: a folder or a link is never replaced");
        if (const auto input = io::inputAt(target)) throw io::OutputError(target, "is " + input->string() + ", an input of the item");
    }
    const auto finished = readJsonFile(staging / "done.json");
    if (!finished) throw io::OutputError(staging / "done.json", "the finished record cannot be read back");
    const auto old = owned ? readJsonFile(itemDir / "done.json") : std::nullopt;
    writeJsonFile(itemDir / "done.json", interimRecord(*finished, old));
    for (const std::string& rel : files)
        if (rel != "done.json") renameInto(staging / rel, itemDir / rel);
    if (owned)
        for (const std::string& rel : *owned)
            if (old && !std::count(files.begin(), files.end(), rel) && unchangedSinceRecorded(itemDir, rel, *old))
                fs::remove(itemDir / rel, ec);  // an output this item no longer makes (files only: folders stay)
    renameInto(staging / "done.json", itemDir / "done.json");
    fs::remove_all(staging, ec);  // batch's own staging folder, now holding only empty folders
}

}  // namespace phasecast::app::batch
