benthic_module(eval
  SOURCES eval_tool.cc colmap_text.cc colour_map.cc coarse_alignment.cc crop.cc errors_ply.cc eval_options.cc
          evaluate.cc global_registration.cc heatmap.cc histogram_svg.cc icp.cc metrics.cc
          model.cc point_index.cc poses.cc sampling.cc similarity.cc
          statistics.cc surface.cc table.cc visibility.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera Eigen3::Eigen
  PRIVATE_DEPS benthic::image benthic::model CGAL::CGAL TBB::tbb nlohmann_json::nlohmann_json)
# Open3D is heavy: only the global registration sees its headers.
target_link_libraries(benthic_eval PRIVATE Open3D::Open3D)
