benthic_module(texture
  SOURCES alpha_expansion.cc atlas_packing.cc face_graph.cc levelling.cc lights.cc observations.cc patches.cc
          photo_consistency.cc run_texture.cc texel_colour.cc texture_atlas.cc texture_input.cc
          texture_options.cc texture_output.cc texture_tool.cc view_selection.cc water_compensation.cc water_fit.cc
          water_refine.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera benthic::water benthic::image
              benthic::mvs Eigen3::Eigen
  PRIVATE_DEPS benthic::model Ceres::ceres TBB::tbb nlohmann_json::nlohmann_json PkgConfig::MAXFLOW)
