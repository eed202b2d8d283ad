benthic_module(camera
  SOURCES calibration.cc calibration_document.cc camera.cc field_of_view.cc flat_port.cc rig.cc stereo_geometry.cc
  PUBLIC_DEPS benthic::core Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_calib3d yaml-cpp Boost::headers)
