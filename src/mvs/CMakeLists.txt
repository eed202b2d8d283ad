benthic_module(mvs
  SOURCES patchmatch.cc patchmatch_options.cc pm_cost.cc pm_propagation.cc pm_pyramid.cc
          pm_views.cc
  PUBLIC_DEPS benthic::core benthic::camera benthic::image Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb)
# The cost's reductions are vectorised through `#pragma omp simd` (no OpenMP runtime).
target_compile_options(benthic_mvs PRIVATE -fopenmp-simd)
