benthic_test(synth noise DEPS benthic::synth)
benthic_test(synth renderer DEPS benthic::synth)
benthic_test(synth survey DEPS benthic::synth benthic::model benthic::camera opencv_core opencv_imgcodecs
             opencv_calib3d OpenMeshCore)
# See src/synth/CMakeLists.txt: a false warning inside OpenMesh's property code.
set_source_files_properties(synth/survey_test.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
benthic_test(synth scale_bars DEPS benthic::synth benthic::model benthic::camera benthic::geometry yaml-cpp)
