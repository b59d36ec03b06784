// Host memory, bounded before it is spent: what a source decodes to, from its header alone (no
// voxel read), and the budget every load is checked against. The budget is a stated fraction of
// the physical memory (DefaultMemoryFraction) unless a command sets it (`--memory-budget MiB`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace phasecast::io {

// The bytes of the frames readVolumeSequence(file) would hold (samples in the scene's types:
// types wider than 32 bits become float32), read from the header only: NIfTI, MetaImage (PLUS
// .igs.mha too), NRRD (PLUS .igs.nrrd, Slicer .seq.nrrd). nullopt for formats whose size is known
// only while reading (DICOM series, VTK images, videos, picture folders): those are bounded by
// their readers' own checks. Throws InputError for a header that cannot be parsed.
struct DecodedSize {
    std::uint64_t bytes = 0;
    std::string field;  // the header field that sets it: "dim", "DimSize", "sizes"
};
std::optional<DecodedSize> decodedBytesOf(const std::filesystem::path& file);

inline constexpr double DefaultMemoryFraction = 0.75;

std::uint64_t physicalMemoryBytes();
// The budget now: set by setMemoryBudgetBytes, else DefaultMemoryFraction of physical memory.
std::uint64_t memoryBudgetBytes();
void setMemoryBudgetBytes(std::uint64_t bytes);  // 0: back to the default

// Throws InputError(file, field, ...) when `bytes` exceed the budget, saying both in MiB and
// how to change the budget. `what` says what needs the memory ("the sources decode to").
void checkMemoryBudget(std::uint64_t bytes, const std::filesystem::path& file, const std::string& field,
                       const std::string& what);

}  // namespace phasecast::io
