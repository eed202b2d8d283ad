# One thin main per executable: parse options, call the library, return an exit code.
function(benthic_tool name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  benthic_warnings(${name})
endfunction()

benthic_tool(benthic-init DEPS benthic::init)
benthic_tool(benthic-synth DEPS benthic::synth)
benthic_tool(benthic-colour DEPS benthic::colour)
benthic_tool(benthic-features DEPS benthic::features)
benthic_tool(benthic-match DEPS benthic::matching)
benthic_tool(benthic-sfm DEPS benthic::sfm)
benthic_tool(benthic-mvs DEPS benthic::mvs)
benthic_tool(benthic-mesh DEPS benthic::mesh)
benthic_tool(benthic-texture DEPS benthic::texture)
benthic_tool(benthic-eval DEPS benthic::eval)
benthic_tool(benthic-run DEPS benthic::run)
benthic_tool(benthic-report DEPS benthic::report)
benthic_tool(benthic-study DEPS benthic::study)
# benthic-run starts benthic-report beside it at the end of every run, and `benthic-run study`
# is benthic-study.
add_dependencies(benthic-run benthic-report benthic-study)

# Every executable, for tools/demo.sh (which needs no tests).
add_custom_target(benthic-tools DEPENDS benthic-init benthic-synth benthic-colour benthic-features
                  benthic-match benthic-sfm benthic-mvs benthic-mesh benthic-texture benthic-eval
                  benthic-run benthic-report benthic-study)
