// Fuzz target: the config file reader (OptionRegistry::ApplyYamlFile, yaml-cpp underneath) with
// the common options and a stage's worth of every option type and bound, then the value checks
// and the dumps. What --dump-config writes must read back to the same options.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/options.h"
#include "benthic/core/tool.h"
#include "harness.h"

namespace {

// Options of each kind a stage registers: bounded and free numbers, choices, lists.
struct StageOptions {
  int iterations = 10;
  int levels = 0;
  double max_error = 4;
  double ratio = 0.8;
  double sigma = 1.6;
  bool refine = false;
  std::string engine = "stereo";
  std::string label;
  std::vector<std::string> images;

  void Register(benthic::OptionRegistry& r) {
    r.Add("iterations", &iterations, "iterations").Range(1, 1000);
    r.Add("levels", &levels, "levels").AtLeast(0);
    r.Add("max-error", &max_error, "pixels").Positive();
    r.Add("ratio", &ratio, "a ratio").Above(0).AtMost(1);
    r.Add("sigma", &sigma, "free");
    r.Add("refine", &refine, "a switch");
    r.AddChoice("engine", &engine, {"stereo", "patchmatch"}, "a choice");
    r.Add("label", &label, "text");
    r.Add("images", &images, "a list");
  }
};

struct Options {
  benthic::OptionRegistry registry;
  benthic::CommonOptions common;
  StageOptions stage;

  Options() {
    common.Register(registry);
    registry.SetGroup("sfm options");
    stage.Register(registry);
  }
};

void Read(std::string_view bytes) {
  Options first;
  first.registry.ApplyYamlFile(benthic::fuzz::WriteInput(bytes, "config.yaml"), "sfm");
  first.registry.CheckValues();
  const std::string json = first.registry.ToJson();
  const std::string dumped = benthic::fuzz::WriteInput(first.registry.ToYaml(), "dumped.yaml");
  Options second;
  try {
    second.registry.ApplyYamlFile(dumped, "sfm");
    second.registry.CheckValues();
  } catch (const benthic::BadInput& e) {
    std::fprintf(stderr, "fuzz config: the dumped config is refused: %s\n", e.what());
    std::abort();
  }
  if (second.registry.ToJson() != json) {
    std::fprintf(stderr, "fuzz config: the dumped config reads back otherwise:\n%s\n%s\n",
                 json.c_str(), second.registry.ToJson().c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  benthic::fuzz::Guard("config", Read, std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
