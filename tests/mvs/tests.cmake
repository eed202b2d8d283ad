benthic_test(mvs patchmatch DEPS benthic::mvs)
