// A gzip file read front to back in bounded memory: ISA-L's igzip inflates 1 MiB reads of the
// file straight into the caller's buffer, so a .nii.gz never exists whole in memory, neither
// packed nor inflated. Concatenated members (gzip -c a >> b, pigz's independent blocks) read as
// one stream, as gzip(1) and zlib's gzread do; every member's CRC-32 and length are checked
// when its end is read. ISA-L was measured against libdeflate and zlib in docs/PERFORMANCE.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

struct inflate_state;

namespace phasecast::io {

class GzipStream {
public:
    explicit GzipStream(const std::filesystem::path& file);  // InputError when it cannot be opened
    ~GzipStream();
    GzipStream(const GzipStream&) = delete;
    GzipStream& operator=(const GzipStream&) = delete;

    // Fills dst with the next `size` bytes of the inflated stream; returns how many there were
    // (fewer only at the end). InputError naming the file for corrupt data.
    std::size_t read(void* dst, std::size_t size);
    // Reads and drops what is left, at most `limit` bytes; returns how many there were.
    std::uint64_t skip(std::uint64_t limit);

private:
    bool refill();
    bool nextMember();
    std::filesystem::path file_;
    std::unique_ptr<FILE, int (*)(FILE*)> in_;
    std::unique_ptr<inflate_state> state_;
    std::vector<unsigned char> packed_;
    bool eof_ = false;   // the file has no more bytes
    bool done_ = false;  // the last member has ended
};

}  // namespace phasecast::io
