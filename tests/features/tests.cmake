benthic_test(features sift DEPS benthic::features)
