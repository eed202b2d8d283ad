benthic_module(image
  SOURCES colmap_depth_map.cc depth_map.cc image.cc image_io.cc image_probe.cc oiio_read.cc sampling.cc
  PUBLIC_DEPS benthic::core Eigen3::Eigen
  PRIVATE_DEPS benthic::camera OpenImageIO::OpenImageIO)
