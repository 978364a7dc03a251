# Planner service (services/mpc_planner): gait schedule + heuristic reference + TV-MPC or convex-MPC baseline.

# The convex-MPC baseline's unit tests live in common/mpc/tests (engineer "gait"); registered here only until
# common/mpc/tests/CMakeLists.txt registers them itself.
if(NOT TARGET convex_mpc_tests AND EXISTS ${PROJECT_SOURCE_DIR}/common/mpc/tests/convex_mpc_test.cpp)
  tvmpc_test(convex_mpc_tests
    SOURCES ${PROJECT_SOURCE_DIR}/common/mpc/tests/convex_mpc_test.cpp
            ${PROJECT_SOURCE_DIR}/common/mpc/tests/test_support.cpp
    DEPS tvmpc_mpc LABELS unit TIMEOUT 60)
endif()

# Core (no DDS): config, gait → heuristic → planner → plan.
tvmpc_library(tvmpc_planner_core SOURCES planner_config.cpp planner_core.cpp DEPS tvmpc_gait tvmpc_mpc tvmpc_config)
tvmpc_test(planner_tests SOURCES tests/planner_core_test.cpp DEPS tvmpc_planner_core LABELS unit TIMEOUT 60)
