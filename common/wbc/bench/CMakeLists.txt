add_executable(wbc_bench wbc_bench.cpp)
target_link_libraries(wbc_bench PRIVATE tvmpc_wbc tvmpc_gait)
target_compile_definitions(wbc_bench PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tvmpc_warnings(wbc_bench)
