# One gtest executable per <unit>_test.cc; its ctest name is <module>/<unit>.
add_library(benthic_testing STATIC testing/testing.cc e2e/survey.cc)
target_include_directories(benthic_testing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(benthic_testing PUBLIC GTest::gtest benthic::core
                      PRIVATE opencv_core opencv_imgcodecs)
target_compile_definitions(benthic_testing PUBLIC
  BENTHIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BENTHIC_TOOLS_DIR="$<TARGET_FILE_DIR:benthic-init>"
  BENTHIC_COLMAP="${BENTHIC_COLMAP_EXECUTABLE}")

function(benthic_test module unit)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(target test_${module}_${unit})
  add_executable(${target} ${module}/${unit}_test.cc)
  target_link_libraries(${target} PRIVATE benthic_testing GTest::gtest_main ${ARG_DEPS})
  benthic_warnings(${target})
  # One ctest per file. No SKIP_REGULAR_EXPRESSION: one skipped test would mark the whole file
  # skipped and hide the failures beside it; gtest prints each skip with its reason.
  add_test(NAME ${module}/${unit} COMMAND ${target})
endfunction()

include(core/tests.cmake OPTIONAL)
include(geometry/tests.cmake OPTIONAL)
include(camera/tests.cmake OPTIONAL)
include(water/tests.cmake OPTIONAL)
include(image/tests.cmake OPTIONAL)
include(model/tests.cmake OPTIONAL)
include(init/tests.cmake OPTIONAL)
include(synth/tests.cmake OPTIONAL)
include(colour/tests.cmake OPTIONAL)
include(features/tests.cmake OPTIONAL)
include(matching/tests.cmake OPTIONAL)
include(sfm/tests.cmake OPTIONAL)
include(mvs/tests.cmake OPTIONAL)
include(mesh/tests.cmake OPTIONAL)
include(texture/tests.cmake OPTIONAL)
include(eval/tests.cmake OPTIONAL)
include(report/tests.cmake OPTIONAL)
include(study/tests.cmake OPTIONAL)
include(e2e/tests.cmake OPTIONAL)

# The module layering of docs/architecture.md, checked on every #include (tests/layering/).
add_test(NAME build/layering
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.sh"
                 "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/module_layers.txt")
