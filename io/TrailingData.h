// The one rule for data longer than its header needs, in every format (NIfTI, MetaImage, NRRD):
// the needed bytes are read and the rest is left alone with a note, as teem and pynrrd do for
// NRRD (a final newline after raw data is common). Shorter data is always refused.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phasecast::io {

// Adds the note for `extraBytes` bytes (or, when the count is unknown, "more bytes") after the
// data; nothing when there are none.
inline void noteTrailingData(std::vector<std::string>* notes, std::uint64_t extraBytes, bool countKnown = true) {
    if (!notes || extraBytes == 0) return;
    notes->push_back((countKnown ? std::to_string(extraBytes) + " byte(s)" : std::string("more bytes")) +
                     " after the image data that the header needs were ignored");
}

}  // namespace phasecast::io
