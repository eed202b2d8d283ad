# benthic_module(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Declares the library target benthic_<NAME> (alias benthic::<NAME>) for one module, with its
# public headers under include/benthic/<NAME>/ and explicit PUBLIC/PRIVATE links: a module sees
# only the modules it names, which is how the layering of docs/architecture.md is enforced.
function(benthic_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(benthic_${name} ${ARG_SOURCES})
  add_library(benthic::${name} ALIAS benthic_${name})
  target_include_directories(benthic_${name} PUBLIC
    "${PROJECT_SOURCE_DIR}/include" "${PROJECT_BINARY_DIR}/generated")
  target_link_libraries(benthic_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  benthic_warnings(benthic_${name})
endfunction()

function(benthic_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(BENTHIC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
