#pragma once
// The program's one logging entry point. Log messages go to stderr, with the time of day,
// through named spdlog loggers that share one sink; the level comes from `--log-level`. Results a command is asked
// for (tables, files) are not log messages and go to stdout.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

namespace pilco::app {

inline constexpr const char* kDefaultLogLevel = "info";

/// The accepted `--log-level` values, from most to least verbose: trace .. off.
const std::vector<std::string>& logLevelNames();

/// Sets the level of every logger, present and future. `level` is one of logLevelNames().
void initLogging(const std::string& level);

/// From now on every logger also appends to `path` (with the date, every level the logger
/// passes, flushed at each message of level info or above): a run folder's run.log.
void addLogFile(const std::filesystem::path& path);

/// The logger called `name` (e.g. the subcommand's name), created on first use.
std::shared_ptr<spdlog::logger> logger(const std::string& name);

}  // namespace pilco::app
