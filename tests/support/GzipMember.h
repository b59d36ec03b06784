// One gzip member of some bytes (zlib, level 1), as `phasecast phantom` and nibabel write
// .nii.gz files; concatenated members make the multi-member files some tools write.
#pragma once

#include <zlib.h>

#include <string>

namespace phasecast::test {

inline std::string gzipMember(const std::string& bytes) {
    z_stream z{};
    deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&z, uLong(bytes.size())), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = uInt(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = uInt(out.size());
    deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

}  // namespace phasecast::test
