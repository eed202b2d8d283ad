benthic_test(sfm import_model DEPS benthic::sfm)
benthic_test(sfm cost_functions DEPS benthic::sfm Ceres::ceres)
benthic_test(sfm tracks DEPS benthic::sfm)
benthic_test(sfm mapper DEPS benthic::sfm)
