benthic_module(model
  SOURCES colmap_model.cc colmap_text.cc colmap_binary.cc poses_file.cc rig_file.cc
          true_model.cc
  PUBLIC_DEPS benthic::core benthic::camera Eigen3::Eigen)
