benthic_module(image
  SOURCES image.cc image_io.cc image_probe.cc sampling.cc
  PUBLIC_DEPS benthic::core Eigen3::Eigen
  PRIVATE_DEPS benthic::camera OpenImageIO::OpenImageIO)
