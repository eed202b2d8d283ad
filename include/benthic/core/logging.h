#pragma once
// Logging through spdlog: one logger, messages to stderr, so that stdout stays free for results
// and `--progress jsonl`. Library code calls spdlog::info/warn/debug directly.
#include <spdlog/spdlog.h>

#include <string>

namespace benthic {

// "trace", "debug", "info", "warn", "error", "off". Throws BadInput for another name.
void SetUpLogging(const std::string& level);

// Current UTC time as ISO 8601 with milliseconds, e.g. "2026-12-14T19:15:55.123Z".
std::string UtcNowIso8601();

}  // namespace benthic
