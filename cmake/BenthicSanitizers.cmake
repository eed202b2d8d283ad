# The instrumented builds (docs/reliability.md):
#  - BENTHIC_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer over everything benthic
#    compiles, an undefined behaviour ending the process; tools/test.sh --sanitize builds it in
#    build-sanitize/ (RelWithDebInfo) and runs the whole suite.
#  - BENTHIC_FUZZ: the same sanitizers plus libFuzzer's coverage instrumentation (clang only);
#    benchmarks/fuzz/run.sh builds the fuzz targets (fuzz/) with it in build-fuzz/.
# Debian's libraries (OpenCV, OpenImageIO, ...) are not instrumented: a fault inside them is
# still caught where benthic's code touches the memory.
option(BENTHIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BENTHIC_FUZZ "Build the fuzz targets with libFuzzer (clang), sanitizers included" OFF)

if(BENTHIC_SANITIZE OR BENTHIC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(BENTHIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BENTHIC_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
