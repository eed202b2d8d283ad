#include "benthic/run/process.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "benthic/core/logging.h"

namespace benthic {
namespace fs = std::filesystem;

bool ParseProgressLine(const std::string& line, ProgressEvent& event) {
  if (line.empty() || line.front() != '{') return false;
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("stage") || !j.contains("done") || !j.contains("total")) {
    return false;
  }
  try {
    event.stage = j.at("stage").get<std::string>();
    event.step = j.value("step", "");
    event.done = j.at("done").get<std::size_t>();
    event.total = j.at("total").get<std::size_t>();
    event.elapsed_s = j.value("elapsed_s", 0.0);
    event.eta_s = j.contains("eta_s") && j["eta_s"].is_number() ? j["eta_s"].get<double>() : -1;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return true;
}

StageResult RunStage(const std::string& stage, const std::string& executable,
                     const std::vector<std::string>& arguments, const std::string& project,
                     ProgressSink& progress) {
  StageResult result;
  result.log_path = (fs::path(project) / "logs" / (stage + ".log")).string();
  std::ofstream log(result.log_path, std::ios::app);
  std::vector<std::string> argv{executable};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  log << "== " << UtcNowIso8601() << " " << command << "\n" << std::flush;

  std::string last_line;
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult process = RunProcess(
      argv,
      [&](const std::string& line) {
        ProgressEvent event;
        if (ParseProgressLine(line, event)) {
          progress.Report(event);
          return;
        }
        log << line << "\n" << std::flush;
        std::fprintf(stdout, "%s\n", line.c_str());
      },
      [&](const std::string& line) {
        log << line << "\n" << std::flush;
        std::fprintf(stderr, "%s\n", line.c_str());
        if (line.empty()) return;
        last_line = line;
        if (line.find("error") != std::string::npos) result.last_error = line;
      });
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_code = process.started ? process.exit_code : 127;
  if (!process.started) result.last_error = executable + " could not be executed";
  if (result.exit_code > 128) {
    result.last_error = "killed by signal " + std::to_string(result.exit_code - 128);
  }
  if (result.last_error.empty()) result.last_error = last_line;
  log << "== exit " << result.exit_code << " after " << result.seconds << " s\n" << std::flush;
  if (!log) {  // the stage's own outcome stands; what it printed went to the terminal too
    spdlog::warn("run: {}: the stage's log could not be written in full (a full disk, no "
                 "permission, or not a file); its output above is the only copy",
                 result.log_path);
  }
  return result;
}

}  // namespace benthic
