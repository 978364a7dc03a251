# Gait scheduling, footstep heuristic and swing trajectories (common/gait, docs/gait.md).
tvmpc_library(tvmpc_gait SOURCES gait_pattern.cpp gait_scheduler.cpp terrain_plane.cpp footstep_planner.cpp
              swing_trajectory.cpp DEPS tvmpc_math)
tvmpc_test(gait_tests
  SOURCES tests/gait_scheduler_test.cpp tests/footstep_planner_test.cpp tests/swing_trajectory_test.cpp
          tests/no_allocation_test.cpp
  DEPS tvmpc_gait tvmpc_allocation_counter LABELS unit TIMEOUT 60)
