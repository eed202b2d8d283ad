benthic_module(colour
  SOURCES colour_tool.cc colour_options.cc correct_colours.cc greyworld.cc
  PUBLIC_DEPS benthic::core benthic::water
  PRIVATE_DEPS benthic::image TBB::tbb opencv_core opencv_imgproc)
