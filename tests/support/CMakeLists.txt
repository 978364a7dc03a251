# Support code for C++ multi-process tests (child processes that are always stopped, domain ids).
tvmpc_library(tvmpc_test_support SOURCES child_process.cpp)
target_compile_definitions(tvmpc_test_support PRIVATE TVMPC_BINARY_DIR="${PROJECT_BINARY_DIR}")
