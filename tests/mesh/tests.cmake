benthic_test(mesh mesh_input DEPS benthic::mesh)
benthic_test(mesh sample_scale DEPS benthic::mesh)
benthic_test(mesh poisson DEPS benthic::mesh benthic::eval benthic::synth)
benthic_test(mesh clean DEPS benthic::mesh)
benthic_test(mesh vertex_attributes DEPS benthic::mesh)
# Open3D's Poisson runs on OpenMP, whose threads spin while they wait: on a machine shared with
# other builds and tests that costs ten times the work (docs/mesh.md).
set_tests_properties(mesh/poisson PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
benthic_test(mesh octree_isosurface DEPS benthic::mesh)
benthic_test(mesh fssr DEPS benthic::mesh GTest::gmock)
