benthic_test(water water DEPS benthic::water)
