benthic_test(model colmap_model DEPS benthic::model)
