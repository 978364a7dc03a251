# Offline comparison of the planners on the paper's motions (engineer "motions"; docs/results.md).
# Added from services/mpc_planner/CMakeLists.txt when that file includes this folder.
tvmpc_library(tvmpc_planner_compare SOURCES scenario.cpp closed_loop.cpp
              DEPS tvmpc_planner_core tvmpc_gait tvmpc_mpc)

add_executable(planner_compare planner_compare.cpp)
target_link_libraries(planner_compare PRIVATE tvmpc_planner_compare CLI11::CLI11)
target_compile_definitions(planner_compare PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tvmpc_warnings(planner_compare)

tvmpc_test(planner_compare_tests SOURCES tests/paper_motions_test.cpp DEPS tvmpc_planner_compare
           LABELS unit TIMEOUT 60)
