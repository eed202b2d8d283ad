# End-to-end tests: the built executables run as a user would run them.
benthic_test(e2e init_cli DEPS benthic::core)
benthic_test(e2e init_kill DEPS benthic::core)
benthic_test(e2e init_colmap DEPS benthic::core)
add_dependencies(test_e2e_init_cli benthic-init benthic-colour)
add_dependencies(test_e2e_init_kill benthic-init)
add_dependencies(test_e2e_init_colmap benthic-init)
benthic_test(e2e synth_cli DEPS benthic::core)
add_dependencies(test_e2e_synth_cli benthic-synth benthic-init)
benthic_test(e2e colour_cli DEPS benthic::core opencv_core opencv_imgcodecs opencv_imgproc
             opencv_features2d)
add_dependencies(test_e2e_colour_cli benthic-colour benthic-init benthic-synth benthic-features)
benthic_test(e2e match_cli DEPS benthic::matching benthic::features benthic::image opencv_core opencv_imgcodecs
             opencv_imgproc)
add_dependencies(test_e2e_match_cli benthic-synth benthic-init benthic-colour benthic-features
                 benthic-match)
benthic_test(e2e eval_cli DEPS benthic::eval benthic::image nlohmann_json::nlohmann_json opencv_core
             opencv_imgcodecs)
add_dependencies(test_e2e_eval_cli benthic-eval benthic-synth)
benthic_test(e2e sfm_cli DEPS benthic::sfm benthic::eval benthic::image nlohmann_json::nlohmann_json)
add_dependencies(test_e2e_sfm_cli benthic-synth benthic-init benthic-colour benthic-features
                 benthic-match benthic-sfm)
benthic_test(e2e mvs_cli DEPS benthic::mvs benthic::image benthic::geometry nlohmann_json::nlohmann_json)
add_dependencies(test_e2e_mvs_cli benthic-synth benthic-init benthic-colour benthic-features
                 benthic-match benthic-sfm benthic-mvs benthic-eval)
benthic_test(e2e run_cli DEPS benthic::core benthic::report nlohmann_json::nlohmann_json)
add_dependencies(test_e2e_run_cli benthic-run benthic-report benthic-synth benthic-init
                 benthic-colour benthic-features benthic-match benthic-sfm benthic-mvs benthic-eval)
benthic_test(e2e mesh_cli DEPS benthic::geometry benthic::core nlohmann_json::nlohmann_json Open3D::Open3D)
add_dependencies(test_e2e_mesh_cli benthic-synth benthic-init benthic-colour benthic-features
                 benthic-match benthic-sfm benthic-mvs benthic-mesh benthic-eval)
# Open3D's Poisson waits on OpenMP threads that spin (tests/mesh/tests.cmake).
set_tests_properties(e2e/mesh_cli PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
benthic_test(e2e texture_cli DEPS benthic::model benthic::geometry nlohmann_json::nlohmann_json)
add_dependencies(test_e2e_texture_cli benthic-synth benthic-init benthic-texture)
benthic_test(e2e study_cli DEPS benthic::core)
add_dependencies(test_e2e_study_cli benthic-run benthic-study benthic-report benthic-synth
                 benthic-init benthic-colour benthic-features benthic-match benthic-sfm
                 benthic-mvs benthic-mesh benthic-eval)
benthic_test(e2e full_disk DEPS benthic::core)
add_dependencies(test_e2e_full_disk benthic-synth benthic-init benthic-colour benthic-features
                 benthic-match benthic-sfm benthic-mvs benthic-mesh benthic-texture benthic-eval)
set_tests_properties(e2e/full_disk PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
