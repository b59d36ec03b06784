#include "io/dicom/DicomValues.h"

#include "io/dicom/DicomTags.h"
#include "io/InputError.h"

#include <gdcmSequenceOfItems.h>

#include <charconv>
#include <cmath>

namespace phasecast::io {

std::optional<std::string> dicomText(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
    if (!ds.FindDataElement(tag)) return std::nullopt;
    const gdcm::DataElement& de = ds.GetDataElement(tag);
    const gdcm::ByteValue* bv = de.GetByteValue();
    if (!bv || bv->GetLength() == 0) return std::nullopt;
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && s[b] == ' ') ++b;
    s.erase(0, b);
    if (s.empty()) return std::nullopt;
    return s;
}

std::vector<double> dicomNumbers(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file) {
    std::vector<double> out;
    const auto s = dicomText(ds, tag);
    if (!s) return out;
    std::size_t start = 0;
    while (start <= s->size()) {
        std::size_t end = s->find('\\', start);
        if (end == std::string::npos) end = s->size();
        std::string item = s->substr(start, end - start);
        while (!item.empty() && item.back() == ' ') item.pop_back();
        std::size_t b = 0;
        while (b < item.size() && (item[b] == ' ' || item[b] == '+')) ++b;
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(item.data() + b, item.data() + item.size(), v);
        if (ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v) || b == item.size())
            throw InputError(file, tagName(tag), "\"" + item + "\" is not a number");
        out.push_back(v);
        start = end + 1;
    }
    return out;
}

std::optional<double> dicomNumber(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file) {
    const auto v = dicomNumbers(ds, tag, file);
    if (v.empty()) return std::nullopt;
    return v.front();
}

std::optional<dvec3> dicomVec3(const std::vector<double>& v, const gdcm::Tag& tag, const std::filesystem::path& file,
                               std::size_t offset) {
    if (v.empty()) return std::nullopt;
    if (v.size() < offset + 3) throw InputError(file, tagName(tag), "expected " + std::to_string(offset + 3) + " numbers");
    return dvec3(v[offset], v[offset + 1], v[offset + 2]);
}

const gdcm::DataSet* dicomItem(const gdcm::DataSet& ds, const gdcm::Tag& sequence, std::size_t index) {
    if (!ds.FindDataElement(sequence)) return nullptr;
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(sequence).GetValueAsSQ();
    if (!sq || index < 1 || sq->GetNumberOfItems() < index) return nullptr;
    return &sq->GetItem(index).GetNestedDataSet();
}

std::size_t dicomItemCount(const gdcm::DataSet& ds, const gdcm::Tag& sequence) {
    if (!ds.FindDataElement(sequence)) return 0;
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(sequence).GetValueAsSQ();
    return sq ? sq->GetNumberOfItems() : 0;
}

const gdcm::DataSet* functionalGroup(const gdcm::DataSet& ds, const gdcm::Tag& macro, std::size_t frame) {
    if (const gdcm::DataSet* perFrame = dicomItem(ds, tags::PerFrameFunctionalGroups, frame))
        if (const gdcm::DataSet* m = dicomItem(*perFrame, macro)) return m;
    if (const gdcm::DataSet* shared = dicomItem(ds, tags::SharedFunctionalGroups))
        if (const gdcm::DataSet* m = dicomItem(*shared, macro)) return m;
    return nullptr;
}

}  // namespace phasecast::io
