benthic_module(study
  SOURCES run_study.cc study_file.cc study_openmvs.cc study_outputs.cc study_page.cc
          study_peers.cc study_rows.cc
  PUBLIC_DEPS benthic::core
  PRIVATE_DEPS benthic::run benthic::report benthic::eval benthic::model nlohmann_json::nlohmann_json
               yaml-cpp)
