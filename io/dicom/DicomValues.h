// Reading values out of a GDCM data set, strictly: text elements without their padding, DS/IS
// numbers that must be numbers (GDCM's Attribute parses "abc" as 0 without a word), sequence
// items, and the functional-group macros of enhanced multi-frame objects. Internal to io/
// (includes GDCM); shared by the header, the per-frame groups and the series readers.
#pragma once

#include "fusion/Math.h"

#include <gdcmDataSet.h>
#include <gdcmTag.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::io {

namespace tags {
inline const gdcm::Tag SharedFunctionalGroups{0x5200, 0x9229};
inline const gdcm::Tag PerFrameFunctionalGroups{0x5200, 0x9230};
inline const gdcm::Tag PlanePositionSequence{0x0020, 0x9113};
inline const gdcm::Tag PlaneOrientationSequence{0x0020, 0x9116};
inline const gdcm::Tag PixelMeasuresSequence{0x0028, 0x9110};
inline const gdcm::Tag CardiacSynchronizationSequence{0x0018, 0x9118};
inline const gdcm::Tag FrameContentSequence{0x0020, 0x9111};
inline const gdcm::Tag PixelValueTransformationSequence{0x0028, 0x9145};
inline const gdcm::Tag GridFrameOffsetVector{0x3004, 0x000c};
// Enhanced US Volume: the same macros in the Volume Frame of Reference.
inline const gdcm::Tag PlanePositionVolumeSequence{0x0020, 0x930e};
inline const gdcm::Tag PlaneOrientationVolumeSequence{0x0020, 0x930f};
inline const gdcm::Tag ImagePositionVolume{0x0020, 0x9301};
inline const gdcm::Tag ImageOrientationVolume{0x0020, 0x9302};
}  // namespace tags

// The value of a text element (DS, IS, UI, CS, ...) without padding; empty when absent.
std::optional<std::string> dicomText(const gdcm::DataSet& ds, const gdcm::Tag& tag);

// The numbers of a DS or IS element (backslash-separated); empty when absent. A value that is
// not a finite number is an InputError naming the tag.
std::vector<double> dicomNumbers(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file);
std::optional<double> dicomNumber(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file);

// Three numbers from `offset` of a list read from `tag`, or empty; fewer is an error.
std::optional<dvec3> dicomVec3(const std::vector<double>& v, const gdcm::Tag& tag, const std::filesystem::path& file,
                               std::size_t offset = 0);

// Item `index` (1-based, as GDCM counts) of a sequence element, or null.
const gdcm::DataSet* dicomItem(const gdcm::DataSet& ds, const gdcm::Tag& sequence, std::size_t index = 1);
std::size_t dicomItemCount(const gdcm::DataSet& ds, const gdcm::Tag& sequence);

// The data set of functional-group macro `macro` (Plane Position, Pixel Measures, ...) for
// frame `frame` (1-based) of an enhanced multi-frame object: from that frame's item of the
// Per-frame Functional Groups Sequence, else from the Shared Functional Groups Sequence.
const gdcm::DataSet* functionalGroup(const gdcm::DataSet& ds, const gdcm::Tag& macro, std::size_t frame = 1);

}  // namespace phasecast::io
