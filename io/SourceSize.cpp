#include "io/SourceSize.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/meta/MetaHeader.h"
#include "io/nifti/NiftiHeaderCheck.h"
#include "io/meta/NrrdHeader.h"
#include "io/TextFields.h"
#include "io/VolumeFileReader.h"

#include <algorithm>
#include <atomic>
#include <cstdio>

#include <unistd.h>

namespace phasecast::io {

namespace {

std::atomic<std::uint64_t> budgetOverride{0};

// The scene keeps 8- and 16-bit samples as they are; anything wider becomes float32.
std::uint64_t sceneSampleBytes(std::uint64_t storedBytes) { return std::min<std::uint64_t>(std::max<std::uint64_t>(storedBytes, 1), 4); }

std::uint64_t product(const std::vector<std::uint64_t>& sizes, const std::filesystem::path& file, const std::string& field) {
    std::uint64_t n = 1;
    for (std::uint64_t s : sizes) {
        if (s != 0 && n > UINT64_MAX / s) throw InputError(file, field, "the sizes overflow");
        n *= s;
    }
    return n;
}

std::uint64_t metaImageBytes(const std::filesystem::path& file) {
    const MetaHeader h = readMetaHeader(file);
    const std::string* dims = h.find("DimSize");
    const std::string* type = h.find("ElementType");
    if (!dims || !type) return 0;  // the reader says what is missing
    std::vector<std::uint64_t> sizes;
    for (const std::string& t : tokens(*dims, ""))
        sizes.push_back(std::uint64_t(parseInteger(t, file, "DimSize", 0, 1ll << 40)));
    if (const std::string* c = h.find("ElementNumberOfChannels"))
        sizes.push_back(std::uint64_t(parseInteger(*c, file, "ElementNumberOfChannels", 1, 1 << 20)));
    const std::string t = lowercase(*type);
    const std::uint64_t stored = t == "met_uchar" || t == "met_char"     ? 1
                                 : t == "met_ushort" || t == "met_short" ? 2
                                                                         : 4;
    return product(sizes, file, "DimSize") * stored;
}

std::uint64_t nrrdBytes(const std::filesystem::path& file) {
    const NrrdLayout L = decodeNrrdHeader(readNrrdHeader(file), file);
    return product(L.sizes, file, "sizes") * sceneSampleBytes(storedTypeSize(L.type));
}

// NIfTI-1 and NIfTI-2 alike: checkNiftiHeader reads only the first 540 (decompressed) bytes and
// gives dims and datatype in one summary for both layouts; no voxel is read or inflated.
std::uint64_t niftiBytes(const std::filesystem::path& file) {
    const NiftiHeaderSummary h = checkNiftiHeader(file);
    const std::uint64_t bytesPerVoxel = std::max(1, h.bitpix / 8);
    // Voxels times the scene's sample size (colour types keep their bytes: 3 or 4 of uint8).
    const std::uint64_t voxels = h.dataBytes / bytesPerVoxel;
    return voxels * (bytesPerVoxel == 3 || h.datatype == 2304 ? bytesPerVoxel : sceneSampleBytes(bytesPerVoxel));
}

std::string mib(std::uint64_t bytes) {
    char text[48];
    std::snprintf(text, sizeof text, "%.0f MiB", double(bytes) / 1048576.0);
    return text;
}

}  // namespace

std::optional<DecodedSize> decodedBytesOf(const std::filesystem::path& file) {
    const std::string format = volumeFileFormatOf(file);  // the formats with a size in the header
    if (format == "NIfTI" || format.rfind("MetaImage", 0) == 0 || format.rfind("NRRD", 0) == 0 || format.rfind("PLUS", 0) == 0)
        requireRegularFile(file);  // a header is never read from a FIFO
    if (format == "NIfTI") return DecodedSize{niftiBytes(file), "dim"};
    if (format == "MetaImage" || format == "PLUS sequence (MetaImage)") return DecodedSize{metaImageBytes(file), "DimSize"};
    if (format == "NRRD" || format == "PLUS sequence (NRRD)") return DecodedSize{nrrdBytes(file), "sizes"};
    return std::nullopt;
}

std::uint64_t physicalMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) : (8ull << 30);
}

std::uint64_t memoryBudgetBytes() {
    const std::uint64_t set = budgetOverride.load();
    return set ? set : std::uint64_t(double(physicalMemoryBytes()) * DefaultMemoryFraction);
}

void setMemoryBudgetBytes(std::uint64_t bytes) { budgetOverride.store(bytes); }

void checkMemoryBudget(std::uint64_t bytes, const std::filesystem::path& file, const std::string& field, const std::string& what) {
    const std::uint64_t budget = memoryBudgetBytes();
    if (bytes <= budget) return;
    const std::string source = budgetOverride.load() ? "set by --memory-budget"
                                                     : "3/4 of the " + mib(physicalMemoryBytes()) + " of physical memory";
    throw InputError(file, field, what + " " + mib(bytes) + ", over the host memory budget of " + mib(budget) + " (" +
                                      source + "; --memory-budget MiB changes it)");
}

}  // namespace phasecast::io
