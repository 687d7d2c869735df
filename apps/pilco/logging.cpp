#include "logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

namespace pilco::app {

namespace {

struct LevelName {
  const char* name;
  spdlog::level::level_enum level;
};

constexpr LevelName kLevels[] = {
    {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug},
    {"info", spdlog::level::info},   {"warn", spdlog::level::warn},
    {"error", spdlog::level::err},   {"critical", spdlog::level::critical},
    {"off", spdlog::level::off},
};

spdlog::level::level_enum& currentLevel() {
  static spdlog::level::level_enum level = spdlog::level::info;
  return level;
}

spdlog::sink_ptr sharedSink() {
  static const spdlog::sink_ptr sink = [] {
    auto s = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    s->set_pattern("%H:%M:%S [%n] [%^%l%$] %v");
    return s;
  }();
  return sink;
}

/// Sinks every logger writes to besides stderr (a run's log file).
std::vector<spdlog::sink_ptr>& extraSinks() {
  static std::vector<spdlog::sink_ptr> sinks;
  return sinks;
}

}  // namespace

const std::vector<std::string>& logLevelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& l : kLevels) out.emplace_back(l.name);
    return out;
  }();
  return names;
}

void initLogging(const std::string& level) {
  for (const auto& l : kLevels) {
    if (level == l.name) {
      currentLevel() = l.level;
      spdlog::apply_all([&](const std::shared_ptr<spdlog::logger>& lg) { lg->set_level(l.level); });
      return;
    }
  }
  // The command line validates the name, so this is a programming error.
  throw std::logic_error("unknown log level '" + level + "'");
}

void addLogFile(const std::filesystem::path& path) {
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path.string(), /*truncate=*/false);
  sink->set_pattern("%Y-%m-%d %H:%M:%S.%e [%n] [%l] %v");
  sink->set_level(spdlog::level::trace);
  extraSinks().push_back(sink);
  spdlog::apply_all([&](const std::shared_ptr<spdlog::logger>& lg) {
    lg->sinks().push_back(sink);
    lg->flush_on(spdlog::level::info);
  });
}

std::shared_ptr<spdlog::logger> logger(const std::string& name) {
  if (auto existing = spdlog::get(name)) return existing;
  std::vector<spdlog::sink_ptr> sinks{sharedSink()};
  sinks.insert(sinks.end(), extraSinks().begin(), extraSinks().end());
  auto lg = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  if (!extraSinks().empty()) lg->flush_on(spdlog::level::info);
  lg->set_level(currentLevel());
  spdlog::register_logger(lg);
  return lg;
}

}  // namespace pilco::app
