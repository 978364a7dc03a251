# State estimation: IMU orientation, MIT's leg/IMU linear Kalman filter, contact trust from the
# planner's timing, terrain plane fit (docs/estimation.md). Pure C++ + Eigen.
tvmpc_library(tvmpc_estimation
  SOURCES orientation_estimator.cpp contact_belief.cpp leg_kalman_filter.cpp plane_fit.cpp
  DEPS tvmpc_math)

tvmpc_test(estimation_tests
  SOURCES tests/kalman_filter_test.cpp tests/plane_fit_test.cpp tests/orientation_test.cpp
          tests/contact_belief_test.cpp
  DEPS tvmpc_estimation tvmpc_allocation_counter LABELS unit TIMEOUT 120)
