# Body planners (common/mpc): the time-varying MPC of the paper and, from engineer "gait", the convex-MPC baseline.
# Every .cpp in this folder belongs to tvmpc_mpc, so new planner files need no edit here.
file(GLOB TVMPC_MPC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tvmpc_library(tvmpc_mpc SOURCES ${TVMPC_MPC_SOURCES} DEPS tvmpc_qp tvmpc_config tvmpc_math)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
if(TVMPC_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
