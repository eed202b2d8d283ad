benthic_module(synth
  SOURCES noise.cc renderer.cc rig_preset.cc scene.cc survey.cc synth_options.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera benthic::water embree
  PRIVATE_DEPS benthic::image benthic::model TBB::tbb yaml-cpp)
