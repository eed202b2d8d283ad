# End-to-end tests: the built executables run as a user would run them.
benthic_test(e2e init_cli DEPS benthic::core)
benthic_test(e2e init_kill DEPS benthic::core)
benthic_test(e2e init_colmap DEPS benthic::core)
add_dependencies(test_e2e_init_cli benthic-init)
add_dependencies(test_e2e_init_kill benthic-init)
add_dependencies(test_e2e_init_colmap benthic-init)
benthic_test(e2e synth_cli DEPS benthic::core)
add_dependencies(test_e2e_synth_cli benthic-synth benthic-init)
