benthic_module(report
  SOURCES coverage.cc histogram.cc html.cc image_sections.cc mesh_view.cc model_sections.cc
          products_section.cc stages_section.cc survey_section.cc thumbnail.cc top_view.cc
          trajectory.cc write_report.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera Eigen3::Eigen
  PRIVATE_DEPS benthic::image benthic::model benthic::run TBB::tbb nlohmann_json::nlohmann_json
               yaml-cpp)
