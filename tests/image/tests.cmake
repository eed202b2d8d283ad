benthic_test(image image_probe DEPS benthic::image opencv_core opencv_imgcodecs)
