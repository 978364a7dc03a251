# Planner service (services/mpc_planner): gait schedule + heuristic reference + TV-MPC or convex-MPC baseline.

# Core (no DDS): config, gait → heuristic → planner → plan.
tvmpc_library(tvmpc_planner_core SOURCES planner_config.cpp planner_core.cpp DEPS tvmpc_gait tvmpc_mpc tvmpc_config)


# Message translation (DDS types ↔ core structs) and the executable.
tvmpc_library(tvmpc_planner_translation SOURCES plan_messages.cpp DEPS tvmpc_planner_core tvmpc_dds)
add_executable(tvmpc_mpc_planner main.cpp)
target_link_libraries(tvmpc_mpc_planner PRIVATE tvmpc_planner_translation tvmpc_service tvmpc_qp)
tvmpc_warnings(tvmpc_mpc_planner)

tvmpc_test(planner_tests SOURCES tests/planner_core_test.cpp tests/plan_messages_test.cpp
           tests/planner_no_allocation_test.cpp tests/planner_closed_loop_test.cpp
           DEPS tvmpc_planner_translation tvmpc_allocation_counter LABELS unit TIMEOUT 60)
tvmpc_test(planner_process_tests SOURCES tests/planner_process_test.cpp DEPS tvmpc_dds tvmpc_test_support LABELS integration TIMEOUT 120)
if(TARGET planner_process_tests)
  add_dependencies(planner_process_tests tvmpc_mpc_planner)
endif()

if(TVMPC_BUILD_BENCHMARKS)
  add_executable(planner_bench bench/planner_bench.cpp)
  target_link_libraries(planner_bench PRIVATE tvmpc_planner_core benchmark::benchmark)
  tvmpc_warnings(planner_bench)
endif()

# Offline planner comparison on the paper's motions (docs/results.md).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compare/CMakeLists.txt)
  add_subdirectory(compare)
endif()
