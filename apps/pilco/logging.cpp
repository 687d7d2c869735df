#include "logging.hpp"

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
    s->set_pattern("[%n] [%^%l%$] %v");
    return s;
  }();
  return sink;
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

std::shared_ptr<spdlog::logger> logger(const std::string& name) {
  if (auto existing = spdlog::get(name)) return existing;
  auto lg = std::make_shared<spdlog::logger>(name, sharedSink());
  lg->set_level(currentLevel());
  spdlog::register_logger(lg);
  return lg;
}

}  // namespace pilco::app
