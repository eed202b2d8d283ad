benthic_module(synth
  SOURCES noise.cc renderer.cc rig_preset.cc scene.cc survey.cc survey_writer.cc synth_options.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera benthic::water embree
  PRIVATE_DEPS benthic::image TBB::tbb yaml-cpp)
