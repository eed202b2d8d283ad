benthic_test(mvs stereo_engine DEPS benthic::mvs)
benthic_test(mvs patchmatch DEPS benthic::mvs)
