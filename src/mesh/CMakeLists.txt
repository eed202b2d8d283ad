benthic_module(mesh
  SOURCES corner_signs.cc fssr.cc fssr_evaluate.cc fssr_function.cc fssr_samples.cc leaf_loops.cc linear_octree.cc
          octree_isosurface.cc polygon_triangulation.cc
  PUBLIC_DEPS benthic::core benthic::geometry Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb)
