benthic_test(mesh octree_isosurface DEPS benthic::mesh)
