benthic_module(run
  SOURCES batch.cc report_step.cc run_options.cc run_pipeline.cc run_summary.cc stage_process.cc
          stages.cc subprocess.cc
  PUBLIC_DEPS benthic::core
  PRIVATE_DEPS benthic::init benthic::colour benthic::features benthic::matching benthic::sfm
               benthic::mvs benthic::mesh benthic::texture benthic::eval benthic::geometry nlohmann_json::nlohmann_json yaml-cpp)
