# Small geometry shared by several layers (pure C++ + Eigen).
tvmpc_library(tvmpc_math SOURCES plane_frame.cpp)
tvmpc_test(math_tests SOURCES tests/plane_frame_test.cpp DEPS tvmpc_math LABELS unit TIMEOUT 30)
