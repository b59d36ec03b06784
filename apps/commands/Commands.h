// The subcommands of `phasecast`. Each returns the process exit code; errors are thrown as
// io::InputError (3), app::UsageError (2), render::ContextError / ShaderError (4),
// io::OutputError (5).
#pragma once

#include "ExitCode.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::app {

struct RenderArgs {
    std::string input;  // empty = the built-in demo
    std::filesystem::path outDir;
    std::string size = "512x512";
    std::string phases = "all";
    std::string view;  // a standard anatomical view; empty = the scene's camera
    // The review workspace: a layout composed into one picture per phase (empty = the scene's),
    // or a list of views written one picture each, DIR/<view>/phase_NNN.png.
    std::string layout;
    std::string views;
    bool overwrite = false;
    bool quiet = false;
    bool annotations = true;  // orientation, phase/time, ED/ES, legend burnt in (--no-annotations)
    // A movie instead of PNG files: `cycles` heart beats at `fps` (MP4 or AVI; PNG frames when
    // no codec opens); fps 0 (the default): one frame per acquired phase (MovieRequest::fps).
    std::filesystem::path movie;
    double cycles = 1.0;
    double fps = 0.0;
    double gpuBudgetMiB = 0.0;  // 0: what the driver reports free (render::GpuScene::defaultBudget)
    std::vector<std::filesystem::path> markups;  // Slicer .mrk.json lines and angles, drawn with their values
};
int runRender(const RenderArgs& args);

struct PhantomArgs {
    std::filesystem::path outDir;
    int size = 128;
    int phases = 20;
    bool overwrite = false;
    int niftiVersion = 0;  // --nifti-version 1 or 2; 0: NIfTI-1 unless a dimension exceeds 32767
};
int runPhantom(const PhantomArgs& args);

struct InfoArgs {
    std::vector<std::string> files;
    bool json = false;
    std::filesystem::path calibration;  // PLUS device-set XML or transform file for tracked sequences
    double bpm = 0.0;                   // heart rate for phases from timestamps
    std::vector<long long> voxel;       // i j k [frame]: also print that voxel's value
};
int runInfo(const InfoArgs& args);

struct ExportArgs {
    std::filesystem::path scene;
    std::filesystem::path outDir;
    bool overwrite = false;
    std::vector<std::filesystem::path> markups;  // measurements added to the scene's (Slicer .mrk.json)
};
int runExport(const ExportArgs& args);

struct BenchArgs {
    std::string input;  // empty = the 256^3 x 20 phantom
    std::string size = "1920x1080";
    int frames = 200;
    int volume = 256;
    int phases = 20;
    double step = 0.5;
    bool fused = false;  // add the phantom's two ultrasound planes and 3D ultrasound
    bool ceiling = false;  // measure the trilinear fetch ceiling first
    std::vector<std::string> modes;  // empty: static, beating, reupload
    std::string layout;  // non-empty: the layout's cost against the 3D view alone (LayoutBench.h)
    bool shading = false;  // also time static and beating shaded
    std::string json;
    bool overwrite = false;  // replace an existing --json file
};
int runBench(const BenchArgs& args);

struct ViewArgs {
    std::string input;  // empty = the built-in demo
    std::filesystem::path capture;
    bool overwrite = false;  // replace an existing capture file
    int afterFrames = 0;
    std::string size = "1280x800";
    std::string script;  // scripted actions (apps/viewer/Script.h)
    double gpuBudgetMiB = 0.0;
    bool annotations = true;
    std::string layout;  // empty = the scene's
    std::filesystem::path record;  // live streams recorded as a PLUS sequence (FILE.igs.mha)
};
int runView(const ViewArgs& args);

struct SimulateArgs {
    std::filesystem::path mr;
    std::filesystem::path outDir;
    std::filesystem::path poses;  // empty: three planes through the volume centre
    bool speckle = true;
    bool overwrite = false;
    int niftiVersion = 0;  // as PhantomArgs::niftiVersion
};
int runSimulateUs(const SimulateArgs& args);

struct LandmarkArgs {
    std::filesystem::path pairs;           // text pairs, or the MR's Slicer markups (.mrk.json)
    std::filesystem::path movingMarkups;   // with .mrk.json pairs: the ultrasound's, paired by label
    std::filesystem::path exportMarkups;   // STEM: write STEM-mr.mrk.json and STEM-us.mrk.json
    std::filesystem::path exportTag;       // FILE.tag: every pair as an MNI tag file (Volumes = 2, RAS)
    std::filesystem::path out;  // ITK transform file for Slicer (optional)
    bool similarity = false;
    bool overwrite = false;
};
int runLandmarks(const LandmarkArgs& args);

// phasecast batch COHORT --out DIR [--shard I/N] [--jobs J] [--resume] [--summarize]
// (docs/BATCH.md); --item ID renders one item in this process (what each worker runs).
struct BatchArgs {
    std::filesystem::path cohort;
    std::filesystem::path outDir;
    std::string shard;  // "I/N"; empty: from SLURM / Kubernetes, else the whole cohort
    int jobs = 1;
    bool resume = false;
    bool summarize = false;
    bool quiet = false;
    bool overwrite = false;  // write into an existing item folder batch did not make (only files it wrote are replaced)
    std::string item;
};
int runBatch(const BatchArgs& args);
struct RegisterArgs {
    std::filesystem::path scene;
    std::string moving;          // the plane or volume layer to register
    std::string phases = "all";  // keys of the moving layer: all, 3, 0-9, 0,5,10-12
    std::filesystem::path init;  // ITK transform (MR fixed) to start from; else the scene's pose
    bool fromLandmarks = false;  // start from the rigid fit of the scene's landmark pairs of --moving
    std::string metric = "mind";  // measured best on the real MR-US pair (docs/PERFORMANCE.md)
    bool similarity = false;
    std::filesystem::path out;       // T.tfm (one key) or T_k.tfm per key plus T.phases.json
    std::filesystem::path sceneOut;  // default: beside --out, <stem>.scene.json
    bool json = false;
    bool overwrite = false;
    bool quiet = false;
    bool acceptPoor = false;  // apply (and write) keys whose verdict is poor
    bool gpu = false;         // MIND-SSC evaluated on the GPU (render/RegistrationMetricPass)
};
// `register` refused a poor result (docs/USER_GUIDE.md): nothing was written.
constexpr int PoorRegistrationExit = toInt(ExitCode::PoorResult);
int runRegister(const RegisterArgs& args);

struct RegisterBenchArgs {
    std::filesystem::path acdcDir;
    int trials = 50;
    int patients = 0;  // 0 = all
    std::uint32_t seed = 1;
    double maxMm = 10.0, maxDegrees = 10.0, minMm = 0.0, minDegrees = 0.0;
    std::string metric = "nmi";
    std::filesystem::path json;
    bool verbose = false;
    bool speckle = true;
    std::string levels = "4,2,1";  // coarsening factors, coarse to fine
    double patchMm = 9.0;          // LC² patch width
    int bins = 16;                 // NMI bins
    bool levelsGiven = false;      // --levels on the command line (else the real-pair defaults)
    // --resect DIR: the real MR-US pair (RESECT case 24) instead of the ACDC trials.
    std::filesystem::path resect;
    int starts = 50;               // seeded 3D starts
    int planes = 20;               // resliced 2D planes
    double planeSizeMm = 60.0, planePixelMm = 0.5;
    double coarseStarts = -1.0;    // the multi-start offset in mm and degrees (-1: the default)
    std::string planeLevels;       // the planes' coarsening factors (empty: realUltrasoundOptions')
    bool planesOnly = false;       // (c) alone: no 3D registrations
};
int runRegisterBench(const RegisterBenchArgs& args);
int runResectBench(const RegisterBenchArgs& args);

// `phasecast` with no arguments: the viewer on the demo, or headless PNGs with no display.
int runDefault();

}  // namespace phasecast::app
