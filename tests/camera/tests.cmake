benthic_test(camera camera DEPS benthic::camera opencv_core opencv_calib3d)
benthic_test(camera calibration DEPS benthic::camera opencv_core opencv_calib3d)
benthic_test(camera rig DEPS benthic::camera)
benthic_test(camera flat_port DEPS benthic::camera)
