benthic_module(image
  SOURCES image.cc image_io.cc image_probe.cc
  PUBLIC_DEPS benthic::core
  PRIVATE_DEPS OpenImageIO::OpenImageIO)
