benthic_test(mesh octree_isosurface DEPS benthic::mesh)
benthic_test(mesh fssr DEPS benthic::mesh GTest::gmock)
