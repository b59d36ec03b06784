#include "io/dicom/DicomPreflight.h"

#include "io/dicom/DicomTags.h"
#include "io/InputError.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace phasecast::io {

namespace {

constexpr std::uint32_t kUndefined = 0xffffffffu;
constexpr int kMaxDepth = 32;  // nested sequences; deeper is a hostile file, not a medical image

// Reads the few header bytes it needs by seeking: values (pixel data above all) are skipped,
// never loaded.
struct Walker {
    const std::filesystem::path& file;
    std::ifstream& in;
    std::size_t fileSize;
    bool explicitVr = true;
    bool bigEndian = false;
    std::size_t maxItems = std::numeric_limits<std::size_t>::max();

    // The bytes around the last one read: headers lie close together, so one read serves many
    // (a seek and a read per byte took seconds over a DICOMDIR's thousands of records).
    mutable std::vector<char> window = std::vector<char>(std::size_t(1) << 16);
    mutable std::size_t windowStart = 0, windowSize = 0;

    std::size_t size() const { return fileSize; }
    std::uint8_t byte(std::size_t at) const {
        if (at < windowStart || at >= windowStart + windowSize) {
            in.clear();
            in.seekg(std::streamoff(at));
            in.read(window.data(), std::streamsize(window.size()));
            windowStart = at;
            windowSize = std::size_t(in.gcount());
            if (windowSize == 0) throw InputError(file, "", "cannot be read at byte " + std::to_string(at));
        }
        return std::uint8_t(window[at - windowStart]);
    }

    [[noreturn]] void fail(std::uint16_t group, std::uint16_t element, const std::string& what) const {
        throw InputError(file, tagName(gdcm::Tag(group, element)), what);
    }
    std::uint16_t u16(std::size_t at) const {
        const std::uint8_t a = byte(at), b = byte(at + 1);
        return bigEndian ? std::uint16_t(a << 8 | b) : std::uint16_t(a | b << 8);
    }
    std::uint32_t u32(std::size_t at) const {
        return bigEndian ? (std::uint32_t(u16(at)) << 16 | u16(at + 2)) : (u16(at) | std::uint32_t(u16(at + 2)) << 16);
    }
    static bool knownVr(const char vr[2]) {  // PS3.5 table 6.2-1
        static const char* kVrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS", "LO", "LT", "OB", "OD", "OF", "OL", "OV",
                                     "OW", "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV"};
        for (const char* v : kVrs)
            if (vr[0] == v[0] && vr[1] == v[1]) return true;
        return false;
    }
    static bool longLength(const char vr[2]) {
        static const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "UC", "UN", "UR", "UT", "SV", "UV"};
        for (const char* v : kLong)
            if (vr[0] == v[0] && vr[1] == v[1]) return true;
        return false;
    }

    // Walks elements from pos up to end (or, for undefined-length items, to an item delimiter).
    // Returns the position after the last element (after the delimiter when one ended it).
    std::size_t dataSet(std::size_t pos, std::size_t end, bool untilDelimiter, int depth, bool metaOnly = false) {
        if (depth > kMaxDepth) fail(0xfffe, 0xe000, "sequences nested deeper than " + std::to_string(kMaxDepth));
        while (pos < end) {
            if (pos + 8 > end) {
                if (end == size())
                    throw InputError(file, "", "the file ends inside an element header at byte " + std::to_string(pos) + " (truncated file)");
                fail(0xfffe, 0xe000, "an element header at byte " + std::to_string(pos) + " runs past the end of its item");
            }
            const std::uint16_t group = u16(pos), element = u16(pos + 2);
            if (metaOnly && group != 0x0002) return pos;
            if (group == 0xfffe && element == 0xe00d) {  // item delimiter
                if (!untilDelimiter) fail(group, element, "an item delimiter outside an item");
                return pos + 8;
            }
            std::uint32_t length;
            std::size_t header;
            bool sequence = false, unknownVr = false;
            if (explicitVr && group != 0xfffe) {
                const char vr[2] = {char(byte(pos + 4)), char(byte(pos + 5))};
                if (!(vr[0] >= 'A' && vr[0] <= 'Z' && vr[1] >= 'A' && vr[1] <= 'Z'))
                    fail(group, element, "malformed element (no value representation) at byte " + std::to_string(pos));
                // An unknown VR is read by GDCM with a 4-byte length where this walk reads 2: the
                // two would disagree on where the element ends (a fuzzed "CR" made GDCM allocate 1.2 GB).
                if (!knownVr(vr))
                    fail(group, element, std::string("unknown value representation '") + vr[0] + vr[1] + "' at byte " + std::to_string(pos));
                if (longLength(vr)) {
                    if (pos + 12 > size()) fail(group, element, "the file ends inside the element header (truncated)");
                    length = u32(pos + 8);
                    header = 12;
                } else {
                    length = u16(pos + 6);
                    header = 8;
                }
                unknownVr = vr[0] == 'U' && vr[1] == 'N';
                sequence = (vr[0] == 'S' && vr[1] == 'Q') || (unknownVr && length == kUndefined);
            } else {
                length = u32(pos + 4);
                header = 8;
                sequence = length == kUndefined;
            }
            pos += header;
            if (length == kUndefined) {
                const bool pixels = group == 0x7fe0 && element == 0x0010;
                if (!sequence && !pixels) fail(group, element, "undefined length on a value that is not a sequence");
                // Items of a sequence, or fragments of encapsulated pixel data, up to (FFFE,E0DD).
                // An undefined-length UN holds implicit VR data (PS3.5 6.2.2).
                const bool savedExplicit = explicitVr;
                if (unknownVr) explicitVr = false;
                pos = items(pos, group, element, depth, pixels);
                explicitVr = savedExplicit;
            } else {
                // A value that runs past the end of its item (of defined length) is where GDCM and
                // this walk part ways: a fuzzed DICOMDIR made GDCM read a garbage length and
                // allocate over 1 GiB.
                if (std::uint64_t(pos) + length > end)
                    fail(group, element,
                         "needs " + std::to_string(length) + " bytes, " +
                             (end == size() ? "the file ends after " + std::to_string(size() - pos) + " (truncated file)"
                                            : "its item ends after " + std::to_string(end - pos)));
                if (sequence && length > 0) items(pos, group, element, depth, false, pos + length);
                pos += length;
            }
        }
        return pos;
    }

    // Items from pos: until a sequence delimiter (definedEnd == 0) or up to definedEnd.
    std::size_t items(std::size_t pos, std::uint16_t group, std::uint16_t element, int depth, bool fragments,
                      std::size_t definedEnd = 0) {
        std::size_t count = 0;
        while (definedEnd == 0 || pos < definedEnd) {
            if (pos + 8 > size()) fail(group, element, "the file ends inside the sequence (truncated file)");
            const std::uint16_t ig = u16(pos), ie = u16(pos + 2);
            const std::uint32_t length = u32(pos + 4);
            pos += 8;
            if (ig == 0xfffe && ie == 0xe0dd) return pos;  // sequence delimiter
            if (!(ig == 0xfffe && ie == 0xe000)) fail(group, element, "malformed sequence: expected an item at byte " + std::to_string(pos - 8));
            if (!fragments && ++count > maxItems)
                fail(group, element, "more than " + std::to_string(maxItems) + " items, the most this kind of file may hold");
            if (length == kUndefined) {
                if (fragments) fail(group, element, "a pixel data fragment of undefined length");
                pos = dataSet(pos, size(), true, depth + 1);
            } else {
                if (std::uint64_t(pos) + length > size())
                    fail(group, element, "an item needs " + std::to_string(length) + " bytes, the file ends after " +
                                             std::to_string(size() - pos) + " (truncated file)");
                if (definedEnd != 0 && std::uint64_t(pos) + length > definedEnd)
                    fail(group, element, "an item needs " + std::to_string(length) + " bytes, its sequence ends after " +
                                             std::to_string(definedEnd - pos));
                if (!fragments) dataSet(pos, pos + length, false, depth + 1);
                pos += length;
            }
        }
        return pos;
    }
};

}  // namespace

void preflightDicom(const std::filesystem::path& file, std::size_t maxSequenceItems) {
    std::error_code ec;
    const std::uint64_t fileSize = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(file, "", "cannot be read: " + ec.message());
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot be opened");
    Walker w{file, in, std::size_t(fileSize)};
    w.maxItems = maxSequenceItems;
    std::size_t pos = 0;
    if (fileSize >= 132) {
        char marker[4];
        in.seekg(128);
        if (in.read(marker, 4) && std::memcmp(marker, "DICM", 4) == 0) pos = 132;
    }
    std::string transferSyntax;
    if (pos + 8 <= fileSize && w.u16(pos) == 0x0002) {
        // File meta information: always explicit VR little endian.
        const std::size_t metaStart = pos;
        if (w.u16(pos + 2) == 0x0000 && pos + 12 <= fileSize &&
            std::uint64_t(pos) + 12 + w.u32(pos + 8) > fileSize)
            throw InputError(file, "(0002,0000) File Meta Information Group Length",
                             "the file ends inside the file meta information (truncated file)");
        pos = w.dataSet(pos, fileSize, false, 0, /*metaOnly=*/true);
        for (std::size_t p = metaStart; p + 8 <= pos;) {  // find (0002,0010)
            const std::uint16_t e = w.u16(p + 2);
            const std::uint16_t len = w.u16(p + 6);
            if (e == 0x0010 && p + 8 + len <= pos) {
                transferSyntax.clear();
                for (std::size_t i = 0; i < len; ++i) transferSyntax.push_back(char(w.byte(p + 8 + i)));
                while (!transferSyntax.empty() && (transferSyntax.back() == '\0' || transferSyntax.back() == ' '))
                    transferSyntax.pop_back();
            }
            const char vr[2] = {char(w.byte(p + 4)), char(w.byte(p + 5))};
            p += Walker::longLength(vr) ? 12 + w.u32(p + 8) : 8 + len;
        }
    } else if (pos == 132) {
        throw InputError(file, "(0002,0000) File Meta Information Group Length", "missing after the DICM marker (truncated file?)");
    } else if (pos == 0 && fileSize < 8) {
        throw InputError(file, "", "too short to be a DICOM file");
    }
    if (transferSyntax == "1.2.840.10008.1.2.1.99") return;  // deflated: not walkable here
    if (transferSyntax == "1.2.840.10008.1.2") {
        w.explicitVr = false;
    } else if (transferSyntax == "1.2.840.10008.1.2.2") {
        w.bigEndian = true;
    } else if (transferSyntax.empty() && pos + 6 <= fileSize) {
        // No meta information (old files): explicit if a value representation follows the tag.
        const std::uint8_t a = w.byte(pos + 4), b = w.byte(pos + 5);
        w.explicitVr = a >= 'A' && a <= 'Z' && b >= 'A' && b <= 'Z';
    }
    if (pos >= fileSize) throw InputError(file, "", "no data set after the file meta information (truncated file?)");
    w.dataSet(pos, fileSize, false, 0);
}

}  // namespace phasecast::io
