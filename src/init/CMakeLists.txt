benthic_module(init
  SOURCES init_tool.cc create_project.cc image_list.cc init_options.cc pairing.cc
  PUBLIC_DEPS benthic::core
  PRIVATE_DEPS benthic::camera benthic::image TBB::tbb)
