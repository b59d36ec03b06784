#include "batch/BatchOutput.h"

#include "io/output/OutputFile.h"
#include "io/InputError.h"
#include "io/JsonFields.h"

#include <cerrno>
#include <ctime>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phasecast::app::batch {

void writeJsonFile(const std::filesystem::path& file, const nlohmann::ordered_json& value) {
    const std::string text = value.dump(2) + "\n";
    // The batch's own records (done.json, shard records, the summary): replaced as a whole.
    io::writeOutputFile(file, io::Overwrite::Yes, text);
}

std::optional<nlohmann::json> readJsonFile(const std::filesystem::path& file) {
    // A regular file reached without a link at its name, opened without waiting (a FIFO planted
    // as done.json must not hang the batch), bounded before it is read.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    struct ::stat st {};
    std::string text;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && std::uintmax_t(st.st_size) <= MaxRecordBytes) {
        text.resize(std::size_t(st.st_size));
        std::size_t got = 0;
        while (got < text.size()) {
            const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            got += std::size_t(n);
        }
        text.resize(got);
    } else {
        st.st_mode = 0;
    }
    ::close(fd);
    if (!S_ISREG(st.st_mode)) return std::nullopt;
    try {
        return io::parseJsonText(text, file);  // the one JSON parser, with its depth bound
    } catch (const io::InputError&) {
        return std::nullopt;
    }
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
