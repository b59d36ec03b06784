#include "io/nifti/GzipStream.h"

#include "io/InputError.h"

#include <isa-l/igzip_lib.h>

#include <algorithm>

namespace phasecast::io {

namespace {
constexpr std::size_t ReadBytes = 1u << 20;  // a fixed cost: 1 MiB reads are as fast as larger ones

const char* reasonOf(int code) {
    switch (code) {
    case ISAL_INCORRECT_CHECKSUM: return "its CRC-32 does not match the data";
    case ISAL_INVALID_WRAPPER:
    case ISAL_UNSUPPORTED_METHOD: return "not a gzip stream";
    default: return "corrupt deflate data";
    }
}
}  // namespace

GzipStream::GzipStream(const std::filesystem::path& file)
    : file_(file), in_(std::fopen(file.string().c_str(), "rb"), &std::fclose), state_(std::make_unique<inflate_state>()) {
    if (!in_) throw InputError(file, "", "cannot open");
    packed_.resize(ReadBytes);
    isal_inflate_init(state_.get());
    state_->crc_flag = ISAL_GZIP;
    state_->avail_in = 0;
}

GzipStream::~GzipStream() = default;

bool GzipStream::refill() {
    if (eof_) return false;
    const std::size_t n = std::fread(packed_.data(), 1, packed_.size(), in_.get());
    if (n == 0) {
        if (std::ferror(in_.get())) throw InputError(file_, "", "cannot read the file");
        eof_ = true;
        return false;
    }
    state_->next_in = packed_.data();
    state_->avail_in = std::uint32_t(n);
    return true;
}

// After a member's trailer: another member follows only if the next bytes are a gzip magic;
// anything else (padding, garbage) ends the stream there, as gzip(1) warns and stops.
bool GzipStream::nextMember() {
    if (state_->avail_in == 0 && !refill()) return false;
    if (state_->avail_in < 2) {  // the magic split across two reads: keep the byte, read on
        const unsigned char first = *state_->next_in;
        if (!refill()) return false;
        if (first != 0x1f || *state_->next_in != 0x8b) return false;
        // Both magic bytes in front of the header parser: the kept one before the fresh read.
        const std::uint32_t n = state_->avail_in;
        packed_.insert(packed_.begin(), first);
        state_->next_in = packed_.data();
        state_->avail_in = n + 1;
    } else if (state_->next_in[0] != 0x1f || state_->next_in[1] != 0x8b) {
        return false;
    }
    unsigned char* next = state_->next_in;
    const std::uint32_t avail = state_->avail_in;
    isal_inflate_reset(state_.get());
    state_->crc_flag = ISAL_GZIP;
    state_->next_in = next;
    state_->avail_in = avail;
    return true;
}

std::size_t GzipStream::read(void* dst, std::size_t size) {
    auto* out = static_cast<unsigned char*>(dst);
    std::size_t got = 0;
    while (got < size && !done_) {
        if (state_->block_state == ISAL_BLOCK_FINISH) {
            if (!nextMember()) {
                done_ = true;
                break;
            }
        }
        if (state_->avail_in == 0 && !refill()) {
            // The file ends inside a member: cut short.
            throw InputError(file_, "data", "the gzip stream ends early or is corrupt (cut short)");
        }
        const std::size_t want = std::min<std::size_t>(size - got, std::size_t(1) << 30);
        state_->next_out = out + got;
        state_->avail_out = std::uint32_t(want);
        const int r = isal_inflate(state_.get());
        got += want - state_->avail_out;
        if (r < 0) throw InputError(file_, "data", std::string("the gzip stream ends early or is corrupt (") + reasonOf(r) + ")");
    }
    return got;
}

std::uint64_t GzipStream::skip(std::uint64_t limit) {
    std::vector<unsigned char> sink(1u << 16);
    std::uint64_t n = 0;
    while (n < limit) {
        const std::size_t got = read(sink.data(), std::size_t(std::min<std::uint64_t>(sink.size(), limit - n)));
        if (got == 0) break;
        n += got;
    }
    return n;
}

}  // namespace phasecast::io
