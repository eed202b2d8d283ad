benthic_test(mvs stereo_engine DEPS benthic::mvs)
