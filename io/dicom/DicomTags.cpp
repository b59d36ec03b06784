#include "io/dicom/DicomTags.h"

#include <gdcmDict.h>
#include <gdcmDicts.h>
#include <gdcmGlobal.h>

#include <cstdio>

namespace phasecast::io {

std::string tagName(const gdcm::Tag& tag) {
    char code[16];
    std::snprintf(code, sizeof code, "(%04X,%04X)", unsigned(tag.GetGroup()), unsigned(tag.GetElement()));
    const gdcm::DictEntry& entry = gdcm::Global::GetInstance().GetDicts().GetDictEntry(tag);
    const char* name = entry.GetName();
    return name && *name ? std::string(code) + " " + name : std::string(code);
}

}  // namespace phasecast::io
