# Project-wide helpers: warnings, sanitizers, test registration.

# Warnings for the project's own targets (never global flags, never -Werror/-march=native).
function(tvmpc_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor>)
  if(TVMPC_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Debian's Simbody was built without NDEBUG: every target including Simbody headers uses this.
function(tvmpc_uses_simbody target)
  target_compile_options(${target} PRIVATE -UNDEBUG)
  target_link_libraries(${target} PRIVATE SimTKsimbody SimTKmath SimTKcommon)
  target_include_directories(${target} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
endfunction()

# A project library: tvmpc_library(NAME SOURCES ... [DEPS ...]); include root is the repo root,
# so headers are included as "common/qp/solver.hpp".
function(tvmpc_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen ${ARG_DEPS})
  tvmpc_warnings(${name})
endfunction()

# A GoogleTest executable registered with CTest: tvmpc_test(NAME SOURCES ... [DEPS ...]
# [LABELS ...] [TIMEOUT s]). Tests run from the build dir; TVMPC_SOURCE_DIR points at the repo.
function(tvmpc_test name)
  if(NOT TVMPC_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TVMPC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  tvmpc_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
    ENVIRONMENT "TVMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR};TVMPC_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()

# Add every immediate subfolder of the current folder that has a CMakeLists.txt.
function(tvmpc_add_subfolders)
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child}
       AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
