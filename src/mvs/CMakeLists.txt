benthic_module(mvs
  SOURCES mvs_tool.cc depth_accuracy.cc dense_image.cc dense_layout.cc dense_steps.cc depth_filter.cc
          depth_normals.cc fusion.cc mvs_options.cc run_mvs.cc stereo_engine.cc workspace.cc
          patchmatch.cc patchmatch_options.cc pm_cost.cc pm_propagation.cc pm_pyramid.cc
          pm_views.cc
  PUBLIC_DEPS benthic::core benthic::geometry benthic::camera benthic::image benthic::model
              Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_calib3d TBB::tbb)
# PatchMatch's cost reductions are vectorised through `#pragma omp simd` (no OpenMP runtime).
target_compile_options(benthic_mvs PRIVATE -fopenmp-simd)
