// Walks the element structure of a DICOM file before GDCM parses it: every element's value
// (and every item and fragment of a sequence) must lie inside the file. The Debian build of
// GDCM keeps its assert()s, and a file cut inside its header aborts the process there; a file
// cut inside the pixel data is padded with zeros and read "at own risk". This check refuses
// both with an InputError naming the element. Values are not interpreted; deflated data sets
// are left to GDCM.
#pragma once

#include <filesystem>

namespace phasecast::io {

void preflightDicom(const std::filesystem::path& file);

}  // namespace phasecast::io
