benthic_test(image image_probe DEPS benthic::image opencv_core opencv_imgcodecs)
benthic_test(image sampling DEPS benthic::image)
benthic_test(image depth_map DEPS benthic::image)
benthic_test(image image_write DEPS benthic::image)
