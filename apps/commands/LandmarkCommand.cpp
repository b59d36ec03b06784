// phasecast landmarks PAIRS [--out FILE.tfm] [--similarity]: the rigid (or similarity)
// transform that best aligns ultrasound landmarks onto their MR partners, its FRE and, with
// held-out pairs, its TRE in mm; written as an ITK transform file that 3D Slicer reads.
#include "Commands.h"
#include "commands/CommandLine.h"

#include "fusion/Landmarks.h"
#include "io/InputError.h"
#include "io/scene/ItkTransformFile.h"
#include "io/scene/LandmarkFile.h"
#include "io/scene/MniTagFile.h"
#include "io/scene/SlicerMarkups.h"
#include "Options.h"
#include "io/output/InputRegistry.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

namespace {

bool isMarkups(const std::filesystem::path& p) {
    const std::string name = p.filename().string();
    return name.size() > 9 && name.compare(name.size() - 9, 9, ".mrk.json") == 0;
}

// The first point list of each Slicer file, paired by label; pairs whose MR point is marked a
// held-out target (io/scene/SlicerMarkups.h) give the TRE, the others are fitted.
io::LandmarkFile readMarkupPairs(const LandmarkArgs& args) {
    if (args.movingMarkups.empty()) throw UsageError("a .mrk.json of the MR needs --moving-markups with the ultrasound's");
    const auto mr = io::readSlicerMarkups(args.pairs), us = io::readSlicerMarkups(args.movingMarkups);
    if (mr.empty()) throw io::InputError(args.pairs, "/markups", "no point list (\"Fiducial\") in the file");
    if (us.empty()) throw io::InputError(args.movingMarkups, "/markups", "no point list (\"Fiducial\") in the file");
    return io::pairByLabel(mr[0], us[0], args.movingMarkups);
}

// Every pair, the fitted ones first, numbered 1..N; the held-out ones marked as targets, so that
// reading the files back (readMarkupPairs) holds them out again.
void exportMarkups(const io::LandmarkFile& pairs, const LandmarkArgs& args) {
    io::MarkupList mr{"mr", {}}, us{"us", {}};
    for (const fusion::LandmarkPairs* set : {&pairs.fit, &pairs.heldOut})
        for (std::size_t i = 0; i < set->a.size(); ++i) {
            const std::string label = std::to_string(mr.points.size() + 1);
            const bool target = set == &pairs.heldOut;
            mr.points.push_back({label, set->a[i], target});
            us.points.push_back({label, set->b[i], target});
        }
    const io::Overwrite o = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    io::writeSlicerMarkups({mr}, args.exportMarkups.string() + "-mr.mrk.json", o);
    io::writeSlicerMarkups({us}, args.exportMarkups.string() + "-us.mrk.json", o);
    std::printf("wrote %s-mr.mrk.json and %s-us.mrk.json\n", args.exportMarkups.string().c_str(), args.exportMarkups.string().c_str());
}

// Every pair, the fitted ones first, as a two-volume MNI tag file (the MR first, RAS on disk).
// A tag file cannot mark held-out targets: read back, every pair is fitted.
void exportTag(const io::LandmarkFile& pairs, const LandmarkArgs& args) {
    io::MniTagPoints tag;
    for (const fusion::LandmarkPairs* set : {&pairs.fit, &pairs.heldOut})
        for (std::size_t i = 0; i < set->a.size(); ++i) {
            tag.first.push_back(set->a[i]);
            tag.second.push_back(set->b[i]);
            tag.labels.push_back(set == &pairs.heldOut ? "held-out target" : "");
        }
    io::writeMniTagFile(tag, args.exportTag, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No,
                        "phasecast landmarks: volume 1 the MR, volume 2 the ultrasound");
    std::printf("wrote %s\n", args.exportTag.string().c_str());
}

io::LandmarkFile readPairs(const LandmarkArgs& args) {
    if (isMarkups(args.pairs)) return readMarkupPairs(args);
    if (io::isMniTagFile(args.pairs)) return io::mniTagPairs(io::readMniTagFile(args.pairs), args.pairs);
    return io::readLandmarkPairs(args.pairs);
}

}  // namespace

int runLandmarks(const LandmarkArgs& args) {
    io::registerInput(args.pairs);
    if (!args.out.empty()) io::checkOutputTarget(args.out, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    if (!args.exportTag.empty()) io::checkOutputTarget(args.exportTag, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    const io::LandmarkFile pairs = readPairs(args);
    fusion::LandmarkFitResult fit;
    try {
        fit = fusion::fitLandmarks(pairs.fit, args.similarity ? fusion::LandmarkFit::Similarity : fusion::LandmarkFit::Rigid);
    } catch (const std::invalid_argument& e) {
        // Too few pairs, or points on one line: bad input, named by its file (exit 3).
        throw io::InputError(args.pairs, "", e.what());
    }
    std::printf("fitted %zu pairs (%s): FRE %.3f mm", pairs.fit.a.size(), args.similarity ? "similarity" : "rigid", fit.freMm);
    if (!pairs.heldOut.a.empty())
        std::printf(", TRE %.3f mm over %zu held-out pairs", fusion::registrationErrorMm(fit.aFromB, pairs.heldOut),
                    pairs.heldOut.a.size());
    if (args.similarity) std::printf(", scale %.5f", fit.scale);
    std::printf("\nreferenceFromModality (MR from US):\n");
    for (int r = 0; r < 4; ++r)
        std::printf("  %12.6f %12.6f %12.6f %12.6f\n", fit.aFromB[0][r], fit.aFromB[1][r], fit.aFromB[2][r], fit.aFromB[3][r]);
    if (!args.out.empty()) {
        // ITK (and Slicer, with the MR as fixed image) stores the resampling direction: it maps
        // fixed (MR) points to moving (US) points, the inverse of referenceFromModality.
        io::writeItkTransform(glm::inverse(fit.aFromB), args.out, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
        std::printf("wrote %s\n", args.out.string().c_str());
    }
    if (!args.exportMarkups.empty()) exportMarkups(pairs, args);
    if (!args.exportTag.empty()) exportTag(pairs, args);
    return 0;
}

Command addLandmarksCommand(CLI::App& cli) {
    auto args = std::make_shared<LandmarkArgs>();
    LandmarkArgs& a = *args;
    auto* cmd = cli.add_subcommand("landmarks", "rigid/similarity registration from MR-US landmark pairs");
    cmd->add_option("pairs", a.pairs, "text file: mrX mrY mrZ usX usY usZ [fit|test] per line, an MNI .tag file (Volumes = 2: MR then US, RAS), or the MR's Slicer .mrk.json")->required();
    cmd->add_option("--out", a.out, "write the transform as an ITK .tfm file (for 3D Slicer)");
    cmd->add_flag("--similarity", a.similarity, "also fit one isotropic scale");
    cmd->add_option("--moving-markups", a.movingMarkups, "with a Slicer .mrk.json for the MR: the ultrasound's .mrk.json (pairs by label)");
    cmd->add_option("--export-markups", a.exportMarkups, "write the fitted pairs as STEM-mr.mrk.json and STEM-us.mrk.json (Slicer, LPS)");
    cmd->add_option("--export-tag", a.exportTag, "write the pairs as an MNI .tag file (IBIS, MINC, CustusX; RAS)");
    cmd->add_flag("--overwrite", a.overwrite, "replace an existing --out file");
    return {cmd, [args] { return runLandmarks(*args); }};
}

}  // namespace phasecast::app
