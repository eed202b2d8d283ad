benthic_test(model colmap_model DEPS benthic::model)
benthic_test(model colmap_text DEPS benthic::model)
benthic_test(model poses_file DEPS benthic::model)
