benthic_module(synth
  SOURCES noise.cc renderer.cc rig_preset.cc scene.cc survey.cc survey_writer.cc synth_options.cc
  PUBLIC_DEPS benthic::core benthic::camera benthic::water embree
  PRIVATE_DEPS benthic::image benthic::model TBB::tbb yaml-cpp OpenMeshCore)
# GCC 12 warns falsely (-Wmaybe-uninitialized) inside OpenMesh's PropertyT<Vec3uc>::push_back,
# which value-initialises; only the file that instantiates it is exempted.
set_source_files_properties(survey_writer.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
