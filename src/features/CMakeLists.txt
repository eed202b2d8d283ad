benthic_module(features
  SOURCES features_tool.cc extract_features.cc features_options.cc sift.cc
  PUBLIC_DEPS benthic::core benthic::image
  PRIVATE_DEPS benthic::camera TBB::tbb opencv_core opencv_features2d)
