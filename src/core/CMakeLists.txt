benthic_module(core
  SOURCES atomic_file.cc database.cc database_features.cc digest.cc error.cc format_header.cc
          intrinsics_source.cc
          logging.cc options.cc options_yaml.cc progress.cc project.cc project_lock.cc
          stage_run.cc threads.cc tool.cc tool_status.cc
  PUBLIC_DEPS spdlog::spdlog
  PRIVATE_DEPS SQLite::SQLite3 TBB::tbb CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json)
