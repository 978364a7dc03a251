# mpc_bench: planner update time vs horizon (run on demand; figures in docs/mpc.md).
add_executable(mpc_bench mpc_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../tests/test_support.cpp)
target_link_libraries(mpc_bench PRIVATE tvmpc_mpc)
tvmpc_warnings(mpc_bench)
