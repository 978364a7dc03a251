add_executable(qp_bench qp_bench.cpp)
target_link_libraries(qp_bench PRIVATE tvmpc_qp CLI11::CLI11)
tvmpc_warnings(qp_bench)
