benthic_module(sfm
  SOURCES sfm_tool.cc bundle_adjustment.cc cost_functions.cc correspondences.cc import_model.cc
          incremental_mapper.cc map_state.cc registration.cc run_sfm.cc sfm_options.cc
          model_statistics.cc point_colours.cc scale_bars.cc scale_bars_file.cc self_calibration.cc
          triangulation.cc tracks.cc
  PUBLIC_DEPS benthic::core benthic::camera benthic::model Eigen3::Eigen
  PRIVATE_DEPS benthic::image Ceres::ceres opencv_core opencv_calib3d TBB::tbb nlohmann_json::nlohmann_json
               yaml-cpp)
