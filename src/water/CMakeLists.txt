benthic_module(water
  SOURCES water.cc
  PUBLIC_DEPS benthic::core)
