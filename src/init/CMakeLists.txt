benthic_module(init
  SOURCES init_tool.cc create_project.cc default_camera.cc image_list.cc init_options.cc
          pairing.cc
  PUBLIC_DEPS benthic::core benthic::camera benthic::image
  PRIVATE_DEPS TBB::tbb)
