// A DICOMDIR (PS3.10 media directory) as a way into one series: its Directory Record Sequence
// (0004,1220) lists PATIENT, STUDY, SERIES and IMAGE records; each IMAGE record's Referenced
// File ID (0004,1500) names a file by its path components below the DICOMDIR's folder. The
// records are taken in the order stored, each IMAGE belonging to the SERIES record before it
// (the depth-first order every writer we know of uses; the offsets (0004,1400)/(0004,1420) that
// encode the tree are not followed).
#include "io/dicom/DicomReader.h"

#include "io/dicom/DicomPreflight.h"
#include "io/dicom/DicomTags.h"
#include "io/dicom/DicomValues.h"
#include "io/dicom/GdcmMessages.h"
#include "io/InputError.h"
#include "io/InputFiles.h"

#include <gdcmReader.h>

#include <cstdio>
#include <map>
#include <sstream>

namespace phasecast::io {

namespace {

const gdcm::Tag kDirectoryRecords(0x0004, 0x1220), kRecordType(0x0004, 0x1430), kReferencedFileId(0x0004, 0x1500);

// The ID as the message shows it: a NUL or another control byte as \xNN.
std::string printable(const std::string& id) {
    std::string out;
    for (unsigned char c : id) {
        if (c >= 0x20 && c < 0x7f) {
            out += char(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        }
    }
    return out;
}

// The file a Referenced File ID names, refused when a component could leave the folder (links
// are resolved and checked by resolveDetachedData).
std::filesystem::path referencedFile(const std::string& id, const std::filesystem::path& dicomdir) {
    std::filesystem::path p = dicomdir.parent_path();
    std::size_t start = 0;
    while (start <= id.size()) {
        std::size_t end = id.find('\\', start);
        if (end == std::string::npos) end = id.size();
        const std::string part = id.substr(start, end - start);
        // A NUL inside a component would cut the name where the operating system reads it.
        if (part.empty() || part == "." || part == ".." || part.find_first_of(std::string("/:\0", 3)) != std::string::npos)
            throw InputError(dicomdir, tagName(kReferencedFileId), "\"" + printable(id) + "\" is not a path below the DICOMDIR's folder");
        p /= part;
        start = end + 1;
    }
    return p;
}

}  // namespace

fusion::VolumeSequence readDicomDir(const std::filesystem::path& dicomdir, const Progress& progress) {
    // Before GDCM: a truncated header would abort in its assert()s, and a DICOMDIR of 100 000
    // records took GDCM 28 s and 275 MB to read before it could be refused.
    preflightDicom(dicomdir, MaxDicomDirRecords);
    GdcmMessages messages;
    gdcm::Reader reader;
    reader.SetFileName(dicomdir.string().c_str());
    if (!reader.Read()) throw InputError(dicomdir, "", "not a readable DICOMDIR (" + messages.summary() + ")");
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    const std::size_t records = dicomItemCount(ds, kDirectoryRecords);
    if (records == 0) throw InputError(dicomdir, tagName(kDirectoryRecords), "missing or empty: not a DICOMDIR");

    std::map<std::string, std::vector<std::filesystem::path>> series;  // Series Instance UID -> files
    std::string current;
    for (std::size_t i = 1; i <= records; ++i) {
        const gdcm::DataSet& record = *dicomItem(ds, kDirectoryRecords, i);
        const std::string type = dicomText(record, kRecordType).value_or("");
        if (type == "SERIES") current = dicomText(record, tags::SeriesInstanceUid).value_or("(no UID, record " + std::to_string(i) + ")");
        else if (type == "IMAGE")
            if (const auto id = dicomText(record, kReferencedFileId)) series[current].push_back(referencedFile(*id, dicomdir));
    }
    if (series.empty()) throw InputError(dicomdir, tagName(kDirectoryRecords), "no IMAGE record references a file");
    if (series.size() > 1) {
        std::ostringstream list;
        for (const auto& [uid, files] : series) list << (list.tellp() > 0 ? ", " : "") << uid << ": " << files.size() << " files";
        throw InputError(dicomdir, "(0020,000E) Series Instance UID",
                         "the DICOMDIR lists " + std::to_string(series.size()) + " series (" + list.str() + "); open one series' folder");
    }
    std::vector<std::filesystem::path>& files = series.begin()->second;
    // The input rules of every detached data file (io/InputFiles.h): a regular file, inside the
    // DICOMDIR's folder once links are resolved (a link inside that leads out is refused too),
    // and registered as an input so that no output replaces it.
    for (auto& f : files) f = resolveDetachedData(dicomdir, f, tagName(kReferencedFileId));
    fusion::VolumeSequence seq = readDicomSeriesFiles(files, dicomdir, progress);
    seq.readReport.path = "DICOMDIR (" + std::to_string(files.size()) + " files) > " + seq.readReport.path;
    return seq;
}

}  // namespace phasecast::io
