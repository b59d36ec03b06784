// phasecast register-bench [ACDC_DIR] [--trials N] [--metric lc2|nmi] [--json FILE]: the
// accuracy table of intensity registration on ultrasound simulated from the ACDC MR at a known
// pose: per patient, N seeded starts up to 10 mm and 10 degrees off, the share recovered within
// 1 mm and 1 degree, error percentiles and CPU time per registration. docs/PERFORMANCE.md holds
// its output.
#include "Commands.h"
#include "commands/CommandLine.h"
#include "Options.h"

#include "fusion/registration/SimulatedTrials.h"
#include "io/output/OutputFile.h"
#include "io/InputError.h"
#include "io/VolumeReader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

}  // namespace

int runRegisterBench(const RegisterBenchArgs& args) {
    if (!args.resect.empty()) return runResectBench(args);
    if (args.acdcDir.empty()) throw UsageError("register-bench: give an ACDC folder or --resect DIR");
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(args.acdcDir, ec))
        if (entry.is_directory()) {
            const fs::path f = entry.path() / (entry.path().filename().string() + "_4d.nii.gz");
            if (fs::is_regular_file(f)) files.push_back(f);
        }
    if (ec || files.empty()) throw io::InputError(args.acdcDir, "", "expected folders patientNNN with patientNNN_4d.nii.gz");
    std::sort(files.begin(), files.end());
    if (args.patients > 0 && std::size_t(args.patients) < files.size()) files.resize(std::size_t(args.patients));

    fusion::TrialOptions options;
    options.trials = args.trials;
    options.seed = args.seed;
    options.maxMm = args.maxMm;
    options.maxDegrees = args.maxDegrees;
    options.minMm = args.minMm;
    options.minDegrees = args.minDegrees;
    const auto metric = fusion::registrationMetricFromName(args.metric);
    if (!metric) throw UsageError("--metric: expected nmi, lc2 or mind");
    options.registration.metric = *metric;
    options.registration.lc2PatchMm = args.patchMm;
    options.registration.bins = args.bins;
    options.registration.levels.clear();
    std::stringstream levels(args.levels);
    for (std::string part; std::getline(levels, part, ',');) {
        int f = 0;
        if (std::sscanf(part.c_str(), "%d", &f) != 1 || f < 1 || f > 64) throw UsageError("--levels: expected factors 1-64 such as 4,2,1");
        options.registration.levels.push_back(f);
    }
    nlohmann::ordered_json table = nlohmann::ordered_json::array();
    std::printf("%-12s %6s %9s %9s %9s %9s %8s %6s\n", "patient", "trials", "recovered", "mm p50", "mm p95", "deg p95",
                "s/reg", "evals");
    for (const fs::path& file : files) {
        const fusion::VolumeSequence mr = io::readVolumeSequence(file);
        const std::size_t frame = mr.endDiastoleFrame >= 0 ? std::size_t(mr.endDiastoleFrame) : 0;
        fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, args.seed);
        sim.speckle.enabled = args.speckle;
        const std::vector<fusion::TrialResult> r = fusion::runSimulatedTrials(mr, frame, sim, options);
        std::vector<double> mm, deg, seconds, evals, failedStartMm;
        int recovered = 0;
        for (const auto& t : r) {
            mm.push_back(t.errorMm), deg.push_back(t.errorDegrees), seconds.push_back(t.seconds), evals.push_back(t.evaluations);
            recovered += t.recovered;
            if (!t.recovered) failedStartMm.push_back(t.startMm);
        }
        const std::string name = file.parent_path().filename().string();
        const double share = double(recovered) / double(r.size());
        double meanSeconds = 0.0;
        for (double s : seconds) meanSeconds += s / double(seconds.size());
        std::printf("%-12s %6zu %8.0f%% %9.3f %9.3f %9.3f %8.3f %6.0f\n", name.c_str(), r.size(), 100.0 * share,
                    percentile(mm, 0.5), percentile(mm, 0.95), percentile(deg, 0.95), meanSeconds, percentile(evals, 0.5));
        for (const auto& t : r)
            if (args.verbose) std::printf("    start %6.2f mm %6.2f deg -> %7.3f mm %7.3f deg %s\n", t.startMm, t.startDegrees, t.errorMm,
                                          t.errorDegrees, t.recovered ? "" : "MISSED");
        table.push_back({{"patient", name}, {"frame", frame}, {"trials", r.size()}, {"recovered", share},
                         {"errorMmMedian", percentile(mm, 0.5)}, {"errorMmP95", percentile(mm, 0.95)},
                         {"errorDegreesP95", percentile(deg, 0.95)}, {"secondsPerRegistration", meanSeconds}});
    }
    if (!args.json.empty()) {
        nlohmann::ordered_json out{{"metric", args.metric}, {"maxMm", args.maxMm}, {"maxDegrees", args.maxDegrees},
                                   {"minMm", args.minMm}, {"minDegrees", args.minDegrees}, {"seed", args.seed}, {"patients", table}};
        const std::string text = out.dump(2) + "\n";
        io::writeOutputFile(args.json, io::Overwrite::Yes, text);
    }
    return 0;
}

Command addRegisterBenchCommand(CLI::App& cli) {
    auto args = std::make_shared<RegisterBenchArgs>();
    RegisterBenchArgs& a = *args;
    auto* cmd = cli.add_subcommand("register-bench", "registration accuracy on ultrasound simulated from the ACDC MR");
    cmd->add_option("acdc", a.acdcDir, "folder of patientNNN/patientNNN_4d.nii.gz");
    cmd->add_option("--resect", a.resect, "folder of Case24-T1.nii.gz and Case24-US.nii.gz: the real MR-US pair instead");
    cmd->add_option("--starts", a.starts, "with --resect: seeded 3D starts")->check(CLI::Range(0, 10000))->capture_default_str();
    cmd->add_option("--planes", a.planes, "with --resect: resliced 2D planes")->check(CLI::Range(0, 10000))->capture_default_str();
    cmd->add_option("--coarse-starts", a.coarseStarts, "with --resect: multi-start offset in mm and degrees (0: none)")->check(CLI::Range(0.0, 30.0));
    cmd->add_option("--trials", a.trials, "seeded starts per patient")->check(CLI::Range(1, 10000))->capture_default_str();
    cmd->add_option("--patients", a.patients, "first N patients (0 = all)")->check(CLI::Range(0, 1000));
    cmd->add_option("--seed", a.seed, "first seed")->capture_default_str();
    cmd->add_option("--max-mm", a.maxMm, "largest start translation")->check(CLI::Range(0.0, 100.0))->capture_default_str();
    cmd->add_option("--max-degrees", a.maxDegrees, "largest start rotation")->check(CLI::Range(0.0, 90.0))->capture_default_str();
    cmd->add_option("--min-mm", a.minMm, "smallest start translation")->check(CLI::Range(0.0, 100.0));
    cmd->add_option("--min-degrees", a.minDegrees, "smallest start rotation")->check(CLI::Range(0.0, 90.0));
    cmd->add_option("--metric", a.metric, "similarity metric (mind-direct, with --resect: MIND's MR descriptors recomputed at every level, as --gpu does)")
        ->check(CLI::IsMember({"lc2", "nmi", "mind", "mind-direct"}))
        ->capture_default_str();
    cmd->add_option("--json", a.json, "write the table as JSON");
    cmd->add_flag("--verbose", a.verbose, "one line per trial");
    cmd->add_flag("!--no-speckle", a.speckle, "simulate without speckle");
    cmd->add_option("--levels", a.levels, "coarsening factors of the ultrasound grid, coarse to fine")
        ->capture_default_str()
        ->each([&a](const std::string&) { a.levelsGiven = true; });
    cmd->add_option("--plane-levels", a.planeLevels, "with --resect: the planes' coarsening factors, e.g. 2,1");
    cmd->add_flag("--planes-only", a.planesOnly, "with --resect: the resliced planes alone (no 3D registrations)");
    cmd->add_option("--patch-mm", a.patchMm, "LC² patch width")->check(CLI::Range(2.0, 100.0))->capture_default_str();
    cmd->add_option("--bins", a.bins, "NMI bins per image")->check(CLI::Range(2, 1024))->capture_default_str();
    return {cmd, [args] { return runRegisterBench(*args); }};
}

}  // namespace phasecast::app
