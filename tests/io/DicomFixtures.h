// Writes small DICOM files with GDCM for the reader tests: an MR slice with chosen geometry,
// trigger time and pixel values, enhanced MR, and an 8-bit ultrasound cine with its timing and
// Sequence of Ultrasound Regions (0018,6011); every tag set explicitly (gdcm::Writer, not ImageWriter, so
// that a test can leave a tag out).
#pragma once

#include "fusion/Math.h"

#include <gdcmAttribute.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace phasecast::test {

namespace detail {
inline gdcm::DataElement sequenceOf(const gdcm::Tag& tag, const std::vector<gdcm::DataSet>& items) {
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems;
    sq->SetLengthToUndefined();
    for (const auto& ds : items) {
        gdcm::Item item;
        item.SetVLToUndefined();
        item.SetNestedDataSet(ds);
        sq->AddItem(item);
    }
    gdcm::DataElement de(tag);
    de.SetVR(gdcm::VR::SQ);
    de.SetValue(*sq);
    de.SetVLToUndefined();
    return de;
}
template <typename A> gdcm::DataSet with(gdcm::DataSet ds, A attribute) {
    ds.Replace(attribute.GetAsDataElement());
    return ds;
}
// The Image Pixel module of a one-sample grey image: MONOCHROME2, `bits` allocated and stored.
inline void putMonochromePixelModule(gdcm::DataSet& ds, int rows, int columns, unsigned short bits, bool isSigned) {
    const auto put = [&](auto attribute) { ds.Replace(attribute.GetAsDataElement()); };
    put(gdcm::Attribute<0x0028, 0x0002>{1});
    put(gdcm::Attribute<0x0028, 0x0004>{"MONOCHROME2"});
    put(gdcm::Attribute<0x0028, 0x0010>{static_cast<unsigned short>(rows)});
    put(gdcm::Attribute<0x0028, 0x0011>{static_cast<unsigned short>(columns)});
    put(gdcm::Attribute<0x0028, 0x0100>{bits});
    put(gdcm::Attribute<0x0028, 0x0101>{bits});
    put(gdcm::Attribute<0x0028, 0x0102>{static_cast<unsigned short>(bits - 1)});
    put(gdcm::Attribute<0x0028, 0x0103>{static_cast<unsigned short>(isSigned ? 1 : 0)});
}
}  // namespace detail

struct MrSlice {
    int columns = 6, rows = 5;
    dvec3 position{0.0};
    dvec3 rowDirection{1.0, 0.0, 0.0}, columnDirection{0.0, 1.0, 0.0};
    dvec2 pixelSpacing{1.0, 1.0};  // x (between columns), y (between rows)
    std::optional<double> triggerTimeMs;
    double nominalIntervalMs = 0.0;
    std::string seriesUid = "1.2.826.0.1.3680043.2.1125.99.1";
    int instanceNumber = 1;
    std::vector<std::int16_t> pixels;  // columns * rows, row by row
    bool withPixelData = true;
};

inline void writeMrSlice(const MrSlice& s, const std::filesystem::path& file) {
    gdcm::Writer writer;
    gdcm::File& f = writer.GetFile();
    f.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = f.GetDataSet();
    const auto put = [&](auto attribute) { ds.Replace(attribute.GetAsDataElement()); };
    gdcm::UIDGenerator uid;
    put(gdcm::Attribute<0x0008, 0x0016>{"1.2.840.10008.5.1.4.1.1.4"});  // MR Image Storage
    put(gdcm::Attribute<0x0008, 0x0018>{uid.Generate()});
    put(gdcm::Attribute<0x0008, 0x0060>{"MR"});
    put(gdcm::Attribute<0x0020, 0x000d>{"1.2.826.0.1.3680043.2.1125.99"});
    put(gdcm::Attribute<0x0020, 0x000e>{s.seriesUid.c_str()});
    put(gdcm::Attribute<0x0020, 0x0013>{s.instanceNumber});
    put(gdcm::Attribute<0x0020, 0x0032>{{s.position.x, s.position.y, s.position.z}});
    put(gdcm::Attribute<0x0020, 0x0037>{{s.rowDirection.x, s.rowDirection.y, s.rowDirection.z, s.columnDirection.x,
                                         s.columnDirection.y, s.columnDirection.z}});
    put(gdcm::Attribute<0x0028, 0x0030>{{s.pixelSpacing.y, s.pixelSpacing.x}});  // row spacing first
    put(gdcm::Attribute<0x0018, 0x0050>{8.0});  // a thickness unlike the pitch: the reader must not use it
    if (s.triggerTimeMs) put(gdcm::Attribute<0x0018, 0x1060>{*s.triggerTimeMs});
    if (s.nominalIntervalMs > 0.0) put(gdcm::Attribute<0x0018, 0x1062>{int(s.nominalIntervalMs)});
    detail::putMonochromePixelModule(ds, s.rows, s.columns, 16, true);
    if (s.withPixelData) {
        if (s.pixels.size() != std::size_t(s.columns) * s.rows) throw std::logic_error("writeMrSlice: pixel count");
        gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
        pixelData.SetVR(gdcm::VR::OW);
        pixelData.SetByteValue(reinterpret_cast<const char*>(s.pixels.data()), std::uint32_t(s.pixels.size() * 2));
        ds.Replace(pixelData);
    }
    writer.SetFileName(file.string().c_str());
    if (!writer.Write()) throw std::runtime_error("could not write " + file.string());
}

}  // namespace phasecast::test

#include <gdcmSequenceOfItems.h>

namespace phasecast::test {

// One frame of an enhanced multi-frame object, as its per-frame functional groups describe it.
struct EnhancedFrame {
    dvec3 position{0.0};
    std::optional<double> triggerDelayMs;   // Cardiac Synchronization > Nominal Cardiac Trigger Delay Time
    std::optional<unsigned> temporalIndex;  // Frame Content > Temporal Position Index
    std::vector<unsigned> dimensionIndex;   // Frame Content > Dimension Index Values
    std::vector<std::int16_t> pixels;       // columns * rows
};

struct EnhancedMr {
    int columns = 6, rows = 5;
    dvec3 rowDirection{1.0, 0.0, 0.0}, columnDirection{0.0, 1.0, 0.0};
    dvec2 pixelSpacing{1.0, 1.0};  // x, y
    double rrIntervalMs = 0.0;     // R-R Interval Time Nominal in every frame's Cardiac Synchronization
    std::vector<EnhancedFrame> frames;
    // Enhanced US Volume: Plane Position/Orientation (Volume) with Image Position/Orientation
    // (Volume), binary FD values, instead of the patient-frame macros.
    bool volumeMacros = false;
};

// Enhanced MR Image Storage with shared (orientation, pixel measures) and per-frame (position,
// cardiac synchronization, frame content) functional groups, no top-level geometry.
inline void writeEnhancedMr(const EnhancedMr& m, const std::filesystem::path& file) {
    using detail::sequenceOf;
    using detail::with;
    gdcm::Writer writer;
    gdcm::File& f = writer.GetFile();
    f.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = f.GetDataSet();
    const auto put = [&](auto attribute) { ds.Replace(attribute.GetAsDataElement()); };
    gdcm::UIDGenerator uid;
    put(gdcm::Attribute<0x0008, 0x0016>{m.volumeMacros ? "1.2.840.10008.5.1.4.1.1.6.2"    // Enhanced US Volume Storage
                                                       : "1.2.840.10008.5.1.4.1.1.4.1"});  // Enhanced MR Image Storage
    put(gdcm::Attribute<0x0008, 0x0018>{uid.Generate()});
    put(gdcm::Attribute<0x0008, 0x0060>{"MR"});
    put(gdcm::Attribute<0x0020, 0x000d>{"1.2.826.0.1.3680043.2.1125.98"});
    put(gdcm::Attribute<0x0020, 0x000e>{"1.2.826.0.1.3680043.2.1125.98.1"});
    put(gdcm::Attribute<0x0020, 0x0013>{1});
    put(gdcm::Attribute<0x0028, 0x0008>{int(m.frames.size())});
    detail::putMonochromePixelModule(ds, m.rows, m.columns, 16, true);

    gdcm::DataSet shared;
    const double cosines[6] = {m.rowDirection.x, m.rowDirection.y, m.rowDirection.z, m.columnDirection.x, m.columnDirection.y, m.columnDirection.z};
    if (m.volumeMacros) {
        gdcm::Attribute<0x0020, 0x9302> o;
        for (unsigned i = 0; i < 6; ++i) o.SetValue(cosines[i], i);
        shared.Replace(sequenceOf(gdcm::Tag(0x0020, 0x930f), {with(gdcm::DataSet(), o)}));
    } else {
        shared.Replace(sequenceOf(gdcm::Tag(0x0020, 0x9116), {with(gdcm::DataSet(), gdcm::Attribute<0x0020, 0x0037>{
            {cosines[0], cosines[1], cosines[2], cosines[3], cosines[4], cosines[5]}})}));
    }
    gdcm::DataSet measures = with(gdcm::DataSet(), gdcm::Attribute<0x0028, 0x0030>{{m.pixelSpacing.y, m.pixelSpacing.x}});
    measures = with(measures, gdcm::Attribute<0x0018, 0x0050>{8.0});  // thickness unlike the pitch: not to be used
    shared.Replace(sequenceOf(gdcm::Tag(0x0028, 0x9110), {measures}));
    ds.Replace(sequenceOf(gdcm::Tag(0x5200, 0x9229), {shared}));

    std::vector<gdcm::DataSet> perFrame;
    std::vector<std::int16_t> pixels;
    for (const EnhancedFrame& e : m.frames) {
        gdcm::DataSet g;
        if (m.volumeMacros) {
            gdcm::Attribute<0x0020, 0x9301> p;
            for (unsigned i = 0; i < 3; ++i) p.SetValue(e.position[int(i)], i);
            g.Replace(sequenceOf(gdcm::Tag(0x0020, 0x930e), {with(gdcm::DataSet(), p)}));
        } else {
            g.Replace(sequenceOf(gdcm::Tag(0x0020, 0x9113), {with(gdcm::DataSet(), gdcm::Attribute<0x0020, 0x0032>{{e.position.x, e.position.y, e.position.z}})}));
        }
        if (e.triggerDelayMs) {
            gdcm::DataSet cardiac = with(gdcm::DataSet(), gdcm::Attribute<0x0020, 0x9153>{*e.triggerDelayMs});
            if (m.rrIntervalMs > 0.0) cardiac = with(cardiac, gdcm::Attribute<0x0020, 0x9251>{m.rrIntervalMs});
            g.Replace(sequenceOf(gdcm::Tag(0x0018, 0x9118), {cardiac}));
        }
        gdcm::DataSet content;
        if (e.temporalIndex) content = with(content, gdcm::Attribute<0x0020, 0x9128>{*e.temporalIndex});
        if (!e.dimensionIndex.empty()) {
            gdcm::Attribute<0x0020, 0x9157> dims;
            dims.SetValues(e.dimensionIndex.data(), unsigned(e.dimensionIndex.size()), true);
            content.Replace(dims.GetAsDataElement());
        }
        g.Replace(sequenceOf(gdcm::Tag(0x0020, 0x9111), {content}));
        perFrame.push_back(g);
        if (e.pixels.size() != std::size_t(m.columns) * m.rows) throw std::logic_error("writeEnhancedMr: pixel count");
        pixels.insert(pixels.end(), e.pixels.begin(), e.pixels.end());
    }
    ds.Replace(sequenceOf(gdcm::Tag(0x5200, 0x9230), perFrame));
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetVR(gdcm::VR::OW);
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), std::uint32_t(pixels.size() * 2));
    ds.Replace(pixelData);
    writer.SetFileName(file.string().c_str());
    if (!writer.Write()) throw std::runtime_error("could not write " + file.string());
}

// One region of a Sequence of Ultrasound Regions: bounds (inclusive), Region Spatial Format,
// Region Data Type, Physical Units (both axes) and Physical Delta (both axes).
struct UltrasoundRegionSpec {
    int x0, y0, x1, y1, format, type, units;
    double delta;
};

// An Ultrasound Multi-frame Image (8-bit MONOCHROME2); each timing tag written only when given.
struct UltrasoundCine {
    int columns = 40, rows = 30, frames = 10;
    std::vector<UltrasoundRegionSpec> regions;  // (0018,6011) left out when empty
    std::optional<double> frameTimeMs;          // (0018,1063)
    std::vector<double> frameTimeVectorMs;      // (0018,1065)
    std::vector<float> rWavesMs;                // (0018,6060)
    int heartRate = 0;                          // (0018,1088) when > 0
    int nominalIntervalMs = 0;                  // (0018,1062) when > 0
    std::string studyUid = "1.2.826.0.1.3680043.2.1125.98";
    std::vector<char> pixels;                   // columns * rows * frames; default i % 200
};

inline void writeUltrasoundCine(const UltrasoundCine& c, const std::filesystem::path& file) {
    gdcm::Writer writer;
    gdcm::File& f = writer.GetFile();
    f.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = f.GetDataSet();
    const auto put = [&](auto attribute) { ds.Replace(attribute.GetAsDataElement()); };
    gdcm::UIDGenerator uid;
    put(gdcm::Attribute<0x0008, 0x0016>{"1.2.840.10008.5.1.4.1.1.3.1"});  // Ultrasound Multi-frame Image Storage
    put(gdcm::Attribute<0x0008, 0x0018>{uid.Generate()});
    put(gdcm::Attribute<0x0008, 0x0060>{"US"});
    put(gdcm::Attribute<0x0020, 0x000d>{c.studyUid.c_str()});
    put(gdcm::Attribute<0x0020, 0x000e>{(c.studyUid + ".1").c_str()});
    put(gdcm::Attribute<0x0028, 0x0008>{c.frames});
    if (c.frameTimeMs) put(gdcm::Attribute<0x0018, 0x1063>{*c.frameTimeMs});
    if (!c.frameTimeVectorMs.empty()) {
        gdcm::Attribute<0x0018, 0x1065> frameTimes;
        frameTimes.SetValues(c.frameTimeVectorMs.data(), unsigned(c.frameTimeVectorMs.size()));
        put(frameTimes);
    }
    if (!c.rWavesMs.empty()) {
        gdcm::Attribute<0x0018, 0x6060> rWaves;
        rWaves.SetValues(c.rWavesMs.data(), unsigned(c.rWavesMs.size()));
        put(rWaves);
    }
    if (c.heartRate > 0) put(gdcm::Attribute<0x0018, 0x1088>{c.heartRate});
    if (c.nominalIntervalMs > 0) put(gdcm::Attribute<0x0018, 0x1062>{c.nominalIntervalMs});
    if (!c.regions.empty()) {
        std::vector<gdcm::DataSet> items;
        for (const UltrasoundRegionSpec& r : c.regions) {
            gdcm::DataSet n;
            const auto add = [&](auto attribute) { n.Replace(attribute.GetAsDataElement()); };
            add(gdcm::Attribute<0x0018, 0x6012>{static_cast<unsigned short>(r.format)});
            add(gdcm::Attribute<0x0018, 0x6014>{static_cast<unsigned short>(r.type)});
            add(gdcm::Attribute<0x0018, 0x6018>{static_cast<unsigned int>(r.x0)});
            add(gdcm::Attribute<0x0018, 0x601a>{static_cast<unsigned int>(r.y0)});
            add(gdcm::Attribute<0x0018, 0x601c>{static_cast<unsigned int>(r.x1)});
            add(gdcm::Attribute<0x0018, 0x601e>{static_cast<unsigned int>(r.y1)});
            add(gdcm::Attribute<0x0018, 0x6024>{static_cast<unsigned short>(r.units)});
            add(gdcm::Attribute<0x0018, 0x6026>{static_cast<unsigned short>(r.units)});
            add(gdcm::Attribute<0x0018, 0x602c>{r.delta});
            add(gdcm::Attribute<0x0018, 0x602e>{r.delta});
            items.push_back(std::move(n));
        }
        ds.Replace(detail::sequenceOf(gdcm::Tag(0x0018, 0x6011), items));
    }
    detail::putMonochromePixelModule(ds, c.rows, c.columns, 8, false);
    std::vector<char> pixels = c.pixels;
    if (pixels.empty()) {
        pixels.resize(std::size_t(c.columns) * c.rows * c.frames);
        for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = char(i % 200);
    }
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetVR(gdcm::VR::OB);
    pixelData.SetByteValue(pixels.data(), std::uint32_t(pixels.size()));
    ds.Replace(pixelData);
    writer.SetFileName(file.string().c_str());
    if (!writer.Write()) throw std::runtime_error("could not write " + file.string());
}

}  // namespace phasecast::test
