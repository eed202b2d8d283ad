# Benchmark harnesses (run by the scripts beside them, never by ctest).
add_executable(bench_colour colour/bench_colour.cc)
target_link_libraries(bench_colour PRIVATE benthic::colour benthic::image benthic::camera
                      benthic::water yaml-cpp)
benthic_warnings(bench_colour)

add_executable(bench_stereo matching/bench_stereo.cc)
target_link_libraries(bench_stereo PRIVATE benthic::matching benthic::eval benthic::image
                      benthic::camera benthic::sfm benthic::synth opencv_core
                      opencv_calib3d)
benthic_warnings(bench_stereo)

add_executable(bench_eval eval/bench_eval.cc)
target_link_libraries(bench_eval PRIVATE benthic::eval TBB::tbb)
benthic_warnings(bench_eval)

add_executable(bench_sfm sfm/bench_sfm.cc)
target_link_libraries(bench_sfm PRIVATE benthic::eval benthic::camera)
benthic_warnings(bench_sfm)

add_executable(bench_mvs mvs/bench_mvs.cc)
target_link_libraries(bench_mvs PRIVATE benthic::mvs)
benthic_warnings(bench_mvs)

add_executable(bench_patchmatch mvs/bench_patchmatch.cc)
target_link_libraries(bench_patchmatch PRIVATE benthic::mvs benthic::model benthic::camera
                      benthic::image opencv_core opencv_imgcodecs opencv_calib3d)
benthic_warnings(bench_patchmatch)

add_executable(bench_mesh mesh/bench_mesh.cc)
target_link_libraries(bench_mesh PRIVATE benthic::mesh benthic::eval benthic::geometry)
benthic_warnings(bench_mesh)
add_executable(bench_texture texture/bench_texture.cc)
target_link_libraries(bench_texture PRIVATE benthic::model)
benthic_warnings(bench_texture)
add_executable(bench_fssr mesh/bench_fssr.cc)
target_link_libraries(bench_fssr PRIVATE benthic::mesh)
benthic_warnings(bench_fssr)
