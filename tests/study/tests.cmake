benthic_test(study study_file DEPS benthic::study)
benthic_test(study study_outputs DEPS benthic::study benthic::eval nlohmann_json::nlohmann_json)
