#include "Log.h"

#include "io/output/OutputError.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <memory>
#include <string>

namespace phasecast::app::log {

namespace {
std::shared_ptr<spdlog::logger> makeChannel() {
    // Unsynchronised stderr: each command logs from one thread at a time (workers are processes).
    auto stderrSink = std::make_shared<spdlog::sinks::stderr_sink_st>();
    stderrSink->set_pattern("%v");
    auto logger = std::make_shared<spdlog::logger>("phasecast", stderrSink);
    logger->set_level(spdlog::level::info);
    logger->flush_on(spdlog::level::trace);  // interleaves with progress lines as printed
    return logger;
}
}  // namespace

spdlog::logger& channel() {
    static const std::shared_ptr<spdlog::logger> logger = makeChannel();
    return *logger;
}

void configure(Level level, const std::filesystem::path& file) {
    const spdlog::level::level_enum l = level == Level::Debug  ? spdlog::level::debug
                                        : level == Level::Warn ? spdlog::level::warn
                                                               : spdlog::level::info;
    channel().set_level(l);
    if (file.empty()) return;
    std::shared_ptr<spdlog::sinks::basic_file_sink_st> fileSink;
    try {
        fileSink = std::make_shared<spdlog::sinks::basic_file_sink_st>(file.string(), false);  // appends
    } catch (const spdlog::spdlog_ex& e) {
        throw io::OutputError(file, std::string("cannot open the log file: ") + e.what());
    }
    fileSink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
    channel().sinks().push_back(fileSink);
}

bool progressShown() { return channel().should_log(spdlog::level::info); }

}  // namespace phasecast::app::log
