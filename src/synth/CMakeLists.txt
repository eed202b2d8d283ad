benthic_module(synth
  SOURCES noise.cc ray_casting.cc renderer.cc rig_preset.cc scale_bars.cc scale_bars_yaml.cc scene.cc
    sensor_response.cc survey.cc
    synth_options.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera benthic::water
  PRIVATE_DEPS benthic::image benthic::model TBB::tbb yaml-cpp)
