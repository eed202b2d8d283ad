// logs/run.json: the outcomes of the last benthic-run in a project (run/run.h).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "benthic/core/error.h"
#include "benthic/run/run.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;

constexpr const char* kFormat = "benthic-run-summary";
constexpr int kVersion = 1;

}  // namespace

std::string RunSummaryPath(const std::string& project) {
  return (fs::path(project) / "logs" / "run.json").string();
}

std::string RunSummaryJson(const RunSummary& summary) {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageOutcome& o : summary.stages) {
    stages.push_back({{"stage", o.stage}, {"outcome", o.outcome}, {"reason", o.reason},
                      {"seconds", o.seconds}});
  }
  const nlohmann::json j = {{"format", kFormat}, {"version", kVersion}, {"ok", summary.ok},
                            {"exit_code", summary.exit_code}, {"stages", stages}};
  return j.dump(2) + "\n";
}

std::optional<RunSummary> ReadRunSummary(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("format", "") != kFormat) {
    throw BadInput(path + ": not a benthic-run summary (format " + kFormat + ")");
  }
  if (j.value("version", 0) > kVersion) {
    throw BadInput(path + ": version " + std::to_string(j.value("version", 0)) +
                   " is newer than this benthic reads (" + std::to_string(kVersion) + ")");
  }
  try {
    RunSummary summary;
    summary.ok = j.at("ok").get<bool>();
    summary.exit_code = j.at("exit_code").get<int>();
    for (const nlohmann::json& s : j.at("stages")) {
      summary.stages.push_back({s.at("stage").get<std::string>(),
                                s.at("outcome").get<std::string>(),
                                s.at("reason").get<std::string>(), s.at("seconds").get<double>()});
    }
    return summary;
  } catch (const nlohmann::json::exception& e) {
    throw BadInput(path + ": a malformed benthic-run summary: " + e.what());
  }
}

}  // namespace benthic
