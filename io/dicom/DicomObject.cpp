#include "io/dicom/DicomObject.h"

#include "io/dicom/DicomPreflight.h"
#include "io/dicom/DicomTags.h"
#include "io/dicom/GdcmMessages.h"
#include "io/InputError.h"

#include <gdcmImage.h>
#include <gdcmImageApplyLookupTable.h>
#include <gdcmImageChangePhotometricInterpretation.h>
#include <gdcmImageChangePlanarConfiguration.h>
#include <gdcmImageReader.h>

#include <algorithm>
#include <cstring>

namespace phasecast::io {

using namespace fusion;
using PI = gdcm::PhotometricInterpretation;

namespace {

// Compressed pixel data larger than this ratio to its decoded size is taken as a lie of the
// header (RLE of a blank frame reaches ~64:1, JPEG 2000 of one a few hundred).
constexpr std::uint64_t kMaxCompressionRatio = 2000;

std::string withReason(std::string message, const GdcmMessages& messages) {
    const std::string why = messages.summary();
    return why.empty() ? message : message + " (GDCM: " + why + ")";
}

ScalarType storedType(const gdcm::PixelFormat& pf, bool& convertToFloat, const std::filesystem::path& file) {
    convertToFloat = false;
    switch (pf.GetScalarType()) {
    case gdcm::PixelFormat::UINT8: return ScalarType::UInt8;
    case gdcm::PixelFormat::INT8: return ScalarType::Int8;
    case gdcm::PixelFormat::UINT16: return ScalarType::UInt16;
    case gdcm::PixelFormat::INT16: return ScalarType::Int16;
    case gdcm::PixelFormat::UINT32:
    case gdcm::PixelFormat::INT32:
    case gdcm::PixelFormat::FLOAT32:
    case gdcm::PixelFormat::FLOAT64: convertToFloat = true; return ScalarType::Float32;
    default:
        throw InputError(file, tagName(tags::BitsAllocated),
                         std::to_string(pf.GetBitsAllocated()) + "-bit pixels are not supported (expected 8, 16 or 32)");
    }
}

// Keeps the Bits Stored bits of each 16-bit value (other bits may hold overlays), sign-extended
// for signed data. The High Bit says where they sit.
void maskStoredBits(std::vector<char>& buffer, const gdcm::PixelFormat& pf) {
    const int stored = pf.GetBitsStored(), high = pf.GetHighBit();
    if (pf.GetBitsAllocated() != 16 || stored >= 16 || stored <= 0 || high < stored - 1) return;
    const int shift = high + 1 - stored;
    const std::uint16_t mask = std::uint16_t((1u << stored) - 1u);
    const bool isSigned = pf.GetPixelRepresentation() == 1;
    for (std::size_t i = 0; i + 1 < buffer.size(); i += 2) {
        std::uint16_t v;
        std::memcpy(&v, buffer.data() + i, 2);
        v = std::uint16_t((v >> shift) & mask);
        if (isSigned && (v & (1u << (stored - 1)))) v = std::uint16_t(v | ~mask);
        std::memcpy(buffer.data() + i, &v, 2);
    }
}

template <typename T>
void appendAsFloat(const char* src, std::size_t count, std::byte* dst) {
    for (std::size_t i = 0; i < count; ++i) {
        T v;
        std::memcpy(&v, src + i * sizeof(T), sizeof(T));
        const float f = float(v);
        std::memcpy(dst + i * 4, &f, 4);
    }
}

}  // namespace

DicomObject readDicomObject(const std::filesystem::path& file) {
    preflightDicom(file);  // before GDCM: a truncated header would abort in its assert()s
    GdcmMessages messages;
    gdcm::ImageReader reader;
    reader.SetFileName(file.string().c_str());
    const bool read = reader.Read();
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    if (!read) {
        if (ds.IsEmpty()) throw InputError(file, "", withReason("not a readable DICOM file", messages));
        if (!ds.FindDataElement(tags::PixelData))
            throw InputError(file, tagName(tags::PixelData), "missing: this DICOM object holds no image");
        throw InputError(file, tagName(tags::PixelData), withReason("could not be read (truncated or damaged file?)", messages));
    }
    DicomObject obj;
    obj.header = parseDicomHeader(ds, file);
    if (!ds.FindDataElement(tags::PixelData) || ds.GetDataElement(tags::PixelData).IsEmpty())
        throw InputError(file, tagName(tags::PixelData), "missing or empty: this DICOM object holds no image");
    obj.header.hasPixelData = true;

    // GDCM filters hold their input through an intrusive SmartPointer: every image handed to one
    // must be owned by a reader or a filter that outlives it, never a local copy.
    gdcm::ImageApplyLookupTable lut;
    gdcm::ImageChangePlanarConfiguration planar;
    const gdcm::Image* current = &reader.GetImage();
    const gdcm::Image& image = *current;
    const unsigned columns = image.GetDimension(0), rows = image.GetDimension(1);
    const unsigned frames = image.GetNumberOfDimensions() > 2 ? image.GetDimension(2) : 1;
    if (columns == 0 || rows == 0 || frames == 0)
        throw InputError(file, tagName(tags::Rows), "the image has no pixels");
    const gdcm::PixelFormat pf = image.GetPixelFormat();
    const unsigned samples = pf.GetSamplesPerPixel();
    if (samples != 1 && samples != 3)
        throw InputError(file, tagName(tags::SamplesPerPixel), "expected 1 or 3, found " + std::to_string(samples));
    const std::uint64_t bytesPerSample = std::uint64_t(pf.GetBitsAllocated() + 7) / 8;
    const std::uint64_t storedBytes = std::uint64_t(columns) * rows * frames * samples * bytesPerSample;
    const PI::PIType pi = image.GetPhotometricInterpretation();
    const bool palette = pi == PI::PALETTE_COLOR;
    // A palette of 16-bit entries decodes to 6 bytes a pixel before its reduction to 8-bit RGB.
    const std::uint64_t decodedBytes = palette ? storedBytes / bytesPerSample * 6 : storedBytes;
    if (decodedBytes > MaxImageBytes)
        throw InputError(file, tagName(tags::NumberOfFrames),
                         std::to_string(columns) + " x " + std::to_string(rows) + " x " + std::to_string(frames) +
                             " frames would take " + std::to_string(decodedBytes >> 20) + " MiB, beyond the limit");

    // The stored pixel data must be able to hold what the header promises before decoding
    // allocates for it: a short native stream is a truncated file, a tiny encapsulated one a
    // header that lies.
    const gdcm::DataElement& pixelData = ds.GetDataElement(tags::PixelData);
    if (const gdcm::ByteValue* bv = pixelData.GetByteValue(); bv && !image.GetTransferSyntax().IsEncapsulated()) {
        if (bv->GetLength() < storedBytes)
            throw InputError(file, tagName(tags::PixelData),
                             "holds " + std::to_string(bv->GetLength()) + " bytes, the header's Rows x Columns x frames needs " +
                                 std::to_string(storedBytes) + " (truncated file?)");
    } else if (const gdcm::SequenceOfFragments* sf = pixelData.GetSequenceOfFragments()) {
        if (sf->GetNumberOfFragments() == 0)
            throw InputError(file, tagName(tags::PixelData), "the compressed pixel data has no fragment");
        if (storedBytes > kMaxCompressionRatio * std::uint64_t(sf->ComputeByteLength()) + (64u << 20))
            throw InputError(file, tagName(tags::PixelData),
                             "the compressed data is far too small for the image the header describes");
    }

    if (palette) {
        lut.SetInput(*current);
        // Not SetRGB8(true): in GDCM 3.0.21 it leaves the second half of a multi-frame output
        // black. A 16-bit result is reduced to 8 bits below.
        if (!lut.Apply())
            throw InputError(file, "(0028,1201) Red Palette Color Lookup Table Data",
                             withReason("the palette could not be applied", messages));
        current = &lut.GetOutput();
    }
    if (current->GetPixelFormat().GetSamplesPerPixel() == 3 && current->GetPlanarConfiguration() == 1) {
        planar.SetInput(*current);
        planar.SetPlanarConfiguration(0);
        if (!planar.Change())
            throw InputError(file, "(0028,0006) Planar Configuration", withReason("could not interleave the colour planes", messages));
        current = &planar.GetOutput();
    }

    const gdcm::Image& decoded = *current;
    const gdcm::PixelFormat outFormat = decoded.GetPixelFormat();
    const unsigned outSamples = outFormat.GetSamplesPerPixel();
    const PI::PIType storedPi = decoded.GetPhotometricInterpretation();
    if (storedPi == PI::ARGB || storedPi == PI::CMYK || storedPi == PI::HSV || storedPi == PI::YBR_PARTIAL_420 ||
        storedPi == PI::YBR_PARTIAL_422 || (storedPi == PI::YBR_FULL_422 && !decoded.GetTransferSyntax().IsEncapsulated()))
        throw InputError(file, tagName(tags::PhotometricInterpretation),
                         std::string(PI::GetPIString(storedPi)) + " pixels are not supported");

    std::vector<char> buffer(decoded.GetBufferLength());
    if (buffer.size() < std::uint64_t(columns) * rows * frames * outSamples * ((outFormat.GetBitsAllocated() + 7) / 8))
        throw InputError(file, tagName(tags::PixelData), "the decoder reports less data than the image needs");
    if (!decoded.GetBuffer(buffer.data()))
        throw InputError(file, tagName(tags::PixelData), withReason("could not be decoded", messages));

    // 16-bit colour (a palette of 16-bit entries, or stored so): keep the high 8 of the stored bits.
    gdcm::PixelFormat format = outFormat;
    if (outSamples == 3 && outFormat.GetBitsAllocated() == 16) {
        const int shift = std::max(0, int(outFormat.GetBitsStored()) - 8);
        const std::size_t n = buffer.size() / 2;
        for (std::size_t i = 0; i < n; ++i) {
            std::uint16_t v;
            std::memcpy(&v, buffer.data() + 2 * i, 2);
            buffer[i] = char(std::min(255, int(v >> shift)));
        }
        buffer.resize(n);
        format = gdcm::PixelFormat(3, 8, 8, 7, 0);
    }

    bool toFloat = false;
    obj.scalarType = storedType(format, toFloat, file);
    obj.components = int(outSamples);
    obj.columns = int(columns);
    obj.rows = int(rows);
    if (outSamples == 3 && obj.scalarType != ScalarType::UInt8)
        throw InputError(file, tagName(tags::BitsAllocated), "colour images must have 8 bits per sample");

    // YBR: JPEG decoders hand back RGB (and GDCM then reports RGB); what is still YBR_FULL here
    // (RLE, native) is converted with GDCM's own CCIR 601 formula.
    const PI::PIType decodedPi = decoded.GetPhotometricInterpretation();
    if (outSamples == 3 && (decodedPi == PI::YBR_FULL || decodedPi == PI::YBR_FULL_422)) {
        auto* p = reinterpret_cast<std::uint8_t*>(buffer.data());
        for (std::size_t i = 0; i + 2 < buffer.size(); i += 3) {
            const std::uint8_t ybr[3] = {p[i], p[i + 1], p[i + 2]};
            gdcm::ImageChangePhotometricInterpretation::YBR2RGB(p + i, ybr, 8);
        }
    }
    maskStoredBits(buffer, format);

    const std::size_t frameBytes = obj.bytesPerFrame();
    const std::size_t srcFrameBytes = std::size_t(columns) * rows * outSamples * ((format.GetBitsAllocated() + 7) / 8);
    const std::size_t values = std::size_t(columns) * rows * outSamples;
    obj.frames.reserve(frames);
    for (unsigned f = 0; f < frames; ++f) {
        auto data = std::make_shared<std::vector<std::byte>>(frameBytes);
        const char* src = buffer.data() + std::size_t(f) * srcFrameBytes;
        if (!toFloat) {
            std::memcpy(data->data(), src, frameBytes);
        } else {
            switch (format.GetScalarType()) {
            case gdcm::PixelFormat::UINT32: appendAsFloat<std::uint32_t>(src, values, data->data()); break;
            case gdcm::PixelFormat::INT32: appendAsFloat<std::int32_t>(src, values, data->data()); break;
            case gdcm::PixelFormat::FLOAT32: appendAsFloat<float>(src, values, data->data()); break;
            default: appendAsFloat<double>(src, values, data->data()); break;
            }
        }
        obj.frames.push_back(std::move(data));
    }
    return obj;
}

}  // namespace phasecast::io
