benthic_test(synth noise DEPS benthic::synth)
benthic_test(synth renderer DEPS benthic::synth)
benthic_test(synth survey DEPS benthic::synth benthic::camera opencv_core opencv_imgcodecs
             opencv_calib3d OpenMeshCore)
