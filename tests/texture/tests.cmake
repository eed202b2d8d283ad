benthic_test(texture alpha_expansion DEPS benthic::texture)
benthic_test(texture atlas_packing DEPS benthic::texture)
benthic_test(texture photo_consistency DEPS benthic::texture)
benthic_test(texture texture_mesh DEPS benthic::texture)
