// The exit codes of every phasecast program (phasecast, phasecast-gpu, phasecast-vtk-peer, the
// viewer's scripted runs, a batch worker): one table, and the one mapping from the exceptions
// the libraries throw to a code and a message (docs/USER_GUIDE.md, docs/BATCH.md).
// Header-only, so that the lean binaries that link no phasecast_app can use it too.
#pragma once

#include "Options.h"
#include "io/InputError.h"
#include "io/output/OutputError.h"
#include "render/GlContext.h"
#include "render/ShaderPreprocessor.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <string>

namespace phasecast::app {

enum class ExitCode : int {
    Ok = 0,
    Error = 1,     // anything unforeseen
    Usage = 2,     // a malformed command line or script action, a value the data cannot meet
    BadInput = 3,  // a missing, truncated or malformed input file (the message names file and field)
    Gpu = 4,       // no OpenGL 4.5 context, a shader that does not build, a picture the GPU cannot hold
    Output = 5,    // an output that could not be written
    PoorResult = 6,  // `register` refused a poor result (nothing written; --accept-poor applies it)
};

struct ExitCodeInfo {
    ExitCode code;
    const char* failureClass;  // a batch item's class (docs/BATCH.md); empty for success
    const char* meaning;
};

inline constexpr ExitCodeInfo ExitCodes[] = {
    {ExitCode::Ok, "", "success"},
    {ExitCode::Error, "error", "anything else"},
    {ExitCode::Usage, "usage", "usage error"},
    {ExitCode::BadInput, "input", "bad input"},
    {ExitCode::Gpu, "gpu", "GPU or context failure"},
    {ExitCode::Output, "output", "output not written"},
    {ExitCode::PoorResult, "poor-result", "registration result refused as poor"},
};

constexpr int toInt(ExitCode code) { return static_cast<int>(code); }

// The table's entry of a process's exit status; nullptr for a status outside it (a signal is
// 128 + its number).
inline const ExitCodeInfo* exitCodeInfo(int status) {
    for (const ExitCodeInfo& info : ExitCodes)
        if (toInt(info.code) == status) return &info;
    return nullptr;
}

// A worker's failure class: the table's, "crashed" past 128 (killed by a signal), else "error".
inline std::string failureClassOf(int status) {
    if (const ExitCodeInfo* info = exitCodeInfo(status)) return info->failureClass;
    return status > 128 ? "crashed" : "error";
}

// A command line CLI11 refused: its help or version (CLI11 says 0) or a usage error. The help
// and the error are printed by CLI11's App::exit.
template <typename CliApp, typename ParseError>
int parseFailureExit(CliApp& app, const ParseError& e) {
    return app.exit(e) == 0 ? toInt(ExitCode::Ok) : toInt(ExitCode::Usage);
}

// What an exception that ends a command means.
struct Failure {
    ExitCode code;
    std::string message;  // what a command prints after "program: "
};

// The one exception -> exit-code mapping. Every output goes through io/output (OutputError), so
// a filesystem error left over is a read: bad input; so is an allocation a file's sizes asked for.
inline Failure failureOf(const std::exception& e) {
    if (dynamic_cast<const UsageError*>(&e)) return {ExitCode::Usage, e.what()};
    if (dynamic_cast<const io::InputError*>(&e)) return {ExitCode::BadInput, e.what()};
    if (dynamic_cast<const io::OutputError*>(&e)) return {ExitCode::Output, std::string("output not written: ") + e.what()};
    if (dynamic_cast<const render::ContextError*>(&e)) return {ExitCode::Gpu, std::string("GPU/context: ") + e.what()};
    if (dynamic_cast<const render::ShaderError*>(&e)) return {ExitCode::Gpu, std::string("shader: ") + e.what()};
    if (const auto* fs = dynamic_cast<const std::filesystem::filesystem_error*>(&e))
        return {ExitCode::BadInput, fs->path1().string() + ": " + fs->code().message()};
    if (dynamic_cast<const std::bad_alloc*>(&e)) return {ExitCode::BadInput, "out of memory"};
    return {ExitCode::Error, e.what()};
}

// Prints a command's failure as "program: message" on stderr.
inline void printFailure(const char* program, const std::string& message) {
    std::fprintf(stderr, "%s: %s\n", program, message.c_str());
}

// Runs a command's body; an exception it throws is reported as "program: message" (by default on
// stderr; `phasecast` reports it through its log channel, Log.h) and becomes the exit code of
// the table.
template <typename Body, typename Report = void (*)(const char*, const std::string&)>
int runCommand(const char* program, Body&& body, Report&& report = printFailure) {
    try {
        return body();
    } catch (const std::exception& e) {
        const Failure f = failureOf(e);
        report(program, f.message);
        return toInt(f.code);
    }
}

}  // namespace phasecast::app
