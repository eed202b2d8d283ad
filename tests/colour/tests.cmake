benthic_test(colour greyworld DEPS benthic::colour benthic::image opencv_core opencv_imgcodecs)
