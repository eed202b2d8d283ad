# benthic_module(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Declares the library target benthic_<NAME> (alias benthic::<NAME>) for one module, with its
# public headers under include/benthic/<NAME>/ and explicit PUBLIC/PRIVATE links: a module sees
# only the modules it names, which is how the layering of docs/architecture.md is enforced: a
# module may link only modules declared before it (configure fails otherwise), and the ctest
# build/layering checks every #include against module_layers.txt (below).
function(benthic_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(benthic_${name} ${ARG_SOURCES})
  add_library(benthic::${name} ALIAS benthic_${name})
  target_include_directories(benthic_${name} PUBLIC
    "${PROJECT_SOURCE_DIR}/include" "${PROJECT_BINARY_DIR}/generated")
  target_link_libraries(benthic_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  benthic_warnings(benthic_${name})
  benthic_record_layers(${name} "${ARG_PUBLIC_DEPS}" "${ARG_PRIVATE_DEPS}")
endfunction()

function(benthic_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(BENTHIC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Records a module's benthic dependencies for the layering check: the global property
# BENTHIC_MODULES lists the modules in declaration order (bottom up), BENTHIC_PUBLIC_<name> and
# BENTHIC_DEPS_<name> their PUBLIC and all benthic:: dependencies.
function(benthic_record_layers name public private)
  set(all "")
  set(pub "")
  foreach(dep IN LISTS public private)
    if(dep MATCHES "^benthic::(.+)$")
      list(APPEND all ${CMAKE_MATCH_1})
    endif()
  endforeach()
  foreach(dep IN LISTS public)
    if(dep MATCHES "^benthic::(.+)$")
      list(APPEND pub ${CMAKE_MATCH_1})
    endif()
  endforeach()
  get_property(known GLOBAL PROPERTY BENTHIC_MODULES)
  foreach(dep IN LISTS all)
    if(NOT dep IN_LIST known)
      message(FATAL_ERROR "module ${name} uses ${dep}, which is not declared below it: a module "
                          "may use only the modules added before it in CMakeLists.txt")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY BENTHIC_MODULES ${name})
  set_property(GLOBAL PROPERTY BENTHIC_DEPS_${name} ${all})
  set_property(GLOBAL PROPERTY BENTHIC_PUBLIC_${name} ${pub})
endfunction()

# Writes <build>/module_layers.txt, one line per module: "<name>: <modules it may include>",
# itself, the modules it links and, through them, what they link PUBLIC.
# tests/layering/check_includes.sh compares every #include with it.
function(benthic_write_layers)
  get_property(modules GLOBAL PROPERTY BENTHIC_MODULES)
  set(text "")
  foreach(m IN LISTS modules)
    get_property(direct GLOBAL PROPERTY BENTHIC_DEPS_${m})
    set(allowed ${m} ${direct})
    set(queue ${direct})
    while(queue)
      list(POP_FRONT queue d)
      get_property(exported GLOBAL PROPERTY BENTHIC_PUBLIC_${d})
      foreach(e IN LISTS exported)
        if(NOT e IN_LIST allowed)
          list(APPEND allowed ${e})
          list(APPEND queue ${e})
        endif()
      endforeach()
    endwhile()
    list(JOIN allowed " " line)
    string(APPEND text "${m}: ${line}\n")
  endforeach()
  file(WRITE "${PROJECT_BINARY_DIR}/module_layers.txt" "${text}")
endfunction()
