// The one diagnostics channel of the phasecast commands (spdlog): warnings, notes and debug lines
// on stderr as the message text alone, so that at the default level what a user or a test reads
// is what it always was. `phasecast --quiet` keeps warnings and errors (and silences progress),
// `--verbose` adds debug lines, `--log-file FILE` also appends every line, timed and levelled,
// to FILE (a batch's or SLURM job's log; docs/USER_GUIDE.md, docs/BATCH.md).
// What a command prints as its result (tables, JSON, `info`) is not a diagnostic: it stays on
// stdout, whatever the level.
#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <utility>

namespace phasecast::app::log {

enum class Level { Debug, Info, Warn };

// Sets the channel's level and, with a file, adds that file's sink (throws io::OutputError when
// it cannot be opened).
void configure(Level level, const std::filesystem::path& file = {});
spdlog::logger& channel();
// Progress bars and counters show at the default and verbose levels only.
bool progressShown();

template <typename... Args>
void debug(spdlog::format_string_t<Args...> format, Args&&... args) {
    channel().debug(format, std::forward<Args>(args)...);
}
template <typename... Args>
void info(spdlog::format_string_t<Args...> format, Args&&... args) {
    channel().info(format, std::forward<Args>(args)...);
}
template <typename... Args>
void warn(spdlog::format_string_t<Args...> format, Args&&... args) {
    channel().warn(format, std::forward<Args>(args)...);
}
template <typename... Args>
void error(spdlog::format_string_t<Args...> format, Args&&... args) {
    channel().error(format, std::forward<Args>(args)...);
}

}  // namespace phasecast::app::log
