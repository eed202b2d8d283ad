benthic_module(mesh
  SOURCES leaf_loops.cc linear_octree.cc octree_isosurface.cc polygon_triangulation.cc
  PUBLIC_DEPS benthic::core benthic::geometry Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb)
