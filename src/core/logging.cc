#include "benthic/core/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <chrono>
#include <ctime>

#include "benthic/core/error.h"

namespace benthic {

void SetUpLogging(const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw BadInput("--log-level is '" + level +
                   "'; it must be one of trace, debug, info, warn, error, off");
  }
  auto logger = spdlog::get("benthic");  // a second run in one process reuses it
  if (!logger) logger = spdlog::stderr_color_mt("benthic");
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  logger->set_level(parsed);
  spdlog::set_default_logger(logger);
}

std::string UtcNowIso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &utc);
  char out[40];
  std::snprintf(out, sizeof(out), "%s.%03dZ", text, static_cast<int>(ms));
  return out;
}

}  // namespace benthic
