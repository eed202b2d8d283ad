benthic_module(matching
  SOURCES match_tool.cc band_estimate.cc descriptor_matcher.cc match_across.cc match_project.cc match_stereo.cc
          matching_options.cc pair_selection.cc photometric_check.cc stereo_check.cc
          rectified_keypoints.cc stereo_limits.cc stereo_matcher.cc two_view.cc vocabulary.cc
  PUBLIC_DEPS benthic::core benthic::camera benthic::image
  PRIVATE_DEPS TBB::tbb opencv_core opencv_calib3d PkgConfig::FLANN)
