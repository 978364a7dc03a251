# Rigid-body model of the quadruped: URDF loader (urdfdom), leg kinematics, floating-base
# dynamics. Pure C++ + Eigen; docs/model.md.
tvmpc_library(tvmpc_model
  SOURCES robot_model.cpp coordinates.cpp leg_kinematics.cpp dynamics.cpp
  DEPS urdfdom::urdfdom_model)

add_subdirectory(tests)
if(TVMPC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
