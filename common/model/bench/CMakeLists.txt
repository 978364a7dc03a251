add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE tvmpc_model)
target_compile_definitions(model_bench PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tvmpc_warnings(model_bench)
tvmpc_uses_simbody(model_bench)  # times the Simbody reference for comparison
