benthic_module(run
  SOURCES run_options.cc run_pipeline.cc stage_process.cc stages.cc subprocess.cc
  PUBLIC_DEPS benthic::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
