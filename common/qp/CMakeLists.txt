# Dense convex QP solver (Goldfarb–Idnani dual active set), its KKT checker and JSON problem I/O.
tvmpc_library(tvmpc_qp
  SOURCES problem.cpp solver.cpp kkt.cpp problem_io.cpp
  DEPS nlohmann_json::nlohmann_json)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
if(TVMPC_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
