benthic_test(report plots DEPS benthic::report)
benthic_test(report rasters DEPS benthic::report benthic::image)
benthic_test(report report DEPS benthic::report benthic::image benthic::model benthic::camera)
