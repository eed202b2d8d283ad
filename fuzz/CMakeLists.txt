# Fuzz targets (docs/reliability.md, "Fuzzing"): one libFuzzer entry point per reader a user's
# file reaches. Under BENTHIC_FUZZ (clang) each links libFuzzer: benchmarks/fuzz/run.sh builds
# them in build-fuzz/ and runs each for a set time. In the plain build each links replay_main.cc
# instead, and ctest runs it over the seeds fuzz_make_seeds writes and the inputs a fuzzer once
# crashed on (fuzz/regressions/<target>/), so that what was fixed stays fixed.
add_library(benthic_fuzz_harness STATIC harness.cc)
target_link_libraries(benthic_fuzz_harness PUBLIC benthic::core)
benthic_warnings(benthic_fuzz_harness)

# target name = the module whose reader it drives
set(benthic_fuzz_targets
    ply=benthic::geometry obj=benthic::geometry colmap_model=benthic::model
    calibration=benthic::camera config=benthic::core image_probe=benthic::image)

set(benthic_fuzz_executables "")
set(benthic_fuzz_names "")
foreach(entry IN LISTS benthic_fuzz_targets)
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 module)
  list(APPEND benthic_fuzz_names ${name})
  add_executable(fuzz_${name} ${name}_fuzz.cc)
  target_link_libraries(fuzz_${name} PRIVATE benthic_fuzz_harness ${module})
  benthic_warnings(fuzz_${name})
  if(BENTHIC_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cc)
  endif()
  list(APPEND benthic_fuzz_executables fuzz_${name})
endforeach()

add_executable(fuzz_make_seeds make_seeds.cc)
target_link_libraries(fuzz_make_seeds PRIVATE benthic_fuzz_harness benthic::geometry
                      benthic::image benthic::model)
benthic_warnings(fuzz_make_seeds)

add_custom_target(fuzz DEPENDS ${benthic_fuzz_executables} fuzz_make_seeds)

if(BENTHIC_BUILD_TESTS AND NOT BENTHIC_FUZZ)
  set(seeds "${CMAKE_CURRENT_BINARY_DIR}/seeds")
  add_test(NAME fuzz/seeds
           COMMAND fuzz_make_seeds "${seeds}" "${PROJECT_SOURCE_DIR}/../shared/data")
  set_tests_properties(fuzz/seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)
  foreach(name IN LISTS benthic_fuzz_names)
    set(inputs "${seeds}/${name}")
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
      list(APPEND inputs "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    endif()
    add_test(NAME fuzz/${name} COMMAND fuzz_${name} ${inputs})
    set_tests_properties(fuzz/${name} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
  endforeach()
endif()
