benthic_test(init pairing DEPS benthic::init)
benthic_test(init image_list DEPS benthic::init)
benthic_test(init default_camera DEPS benthic::init OpenImageIO::OpenImageIO)
