// The subcommands of `phasecast`. Each returns the process exit code; errors are thrown as
// io::InputError (3), app::UsageError (2), render::ContextError / ShaderError (4),
// io::OutputError (5).
#pragma once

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
    bool overwrite = false;
    bool quiet = false;
    // A movie instead of PNG files: `cycles` heart beats at `fps` (MP4 or AVI; PNG frames when
    // no codec opens).
    std::filesystem::path movie;
    double cycles = 1.0;
    double fps = 25.0;
};
int runRender(const RenderArgs& args);

struct PhantomArgs {
    std::filesystem::path outDir;
    int size = 128;
    int phases = 20;
    bool overwrite = false;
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
};
int runView(const ViewArgs& args);

struct SimulateArgs {
    std::filesystem::path mr;
    std::filesystem::path outDir;
    std::filesystem::path poses;  // empty: three planes through the volume centre
    bool speckle = true;
    bool overwrite = false;
};
int runSimulateUs(const SimulateArgs& args);

struct LandmarkArgs {
    std::filesystem::path pairs;
    std::filesystem::path out;  // ITK transform file for Slicer (optional)
    bool similarity = false;
    bool overwrite = false;
};
int runLandmarks(const LandmarkArgs& args);

// `phasecast` with no arguments: the viewer on the demo, or headless PNGs with no display.
int runDefault();

}  // namespace phasecast::app
