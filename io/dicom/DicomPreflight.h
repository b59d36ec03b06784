// Walks the element structure of a DICOM file before GDCM parses it: every element's value
// (and every item and fragment of a sequence) must lie inside the file. The Debian build of
// GDCM keeps its assert()s, and a file cut inside its header aborts the process there; a file
// cut inside the pixel data is padded with zeros and read "at own risk". This check refuses
// both with an InputError naming the element. Values are not interpreted; deflated data sets
// are left to GDCM.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>

namespace phasecast::io {

// The records a DICOMDIR may hold (Directory Record Sequence items). phasecast opens one series
// through it: a study on a disc has a few thousand images; 20 000 records are far more, and
// walking them stays well under a second.
inline constexpr std::size_t MaxDicomDirRecords = 20000;

// `maxSequenceItems`: the most items any one sequence may hold (counted while walking, before
// GDCM reads anything); more is an InputError naming the sequence.
void preflightDicom(const std::filesystem::path& file, std::size_t maxSequenceItems = std::numeric_limits<std::size_t>::max());

}  // namespace phasecast::io
