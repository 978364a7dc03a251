# Typed DDS layer over the Cyclone C API, plus the readable message aliases (messages.hpp).
tvmpc_library(tvmpc_dds
  SOURCES messages.cpp error.cpp participant.cpp qos.cpp endpoint_status.cpp wait_set.cpp
  DEPS tvmpc_msgs CycloneDDS::ddsc)

# JSON form of every message (probe, Python harnesses, launcher).
tvmpc_library(tvmpc_dds_json SOURCES json_codec.cpp DEPS tvmpc_dds nlohmann_json::nlohmann_json)

tvmpc_test(tvmpc_dds_test SOURCES dds_test.cpp DEPS tvmpc_dds tvmpc_allocation_counter LABELS unit TIMEOUT 60)
tvmpc_test(tvmpc_dds_json_test SOURCES json_codec_test.cpp DEPS tvmpc_dds_json LABELS unit TIMEOUT 60)

if(TVMPC_BUILD_BENCHMARKS)
  add_executable(tvmpc_dds_bench dds_bench.cpp)
  target_link_libraries(tvmpc_dds_bench PRIVATE tvmpc_dds_json benchmark::benchmark)
  target_compile_definitions(tvmpc_dds_bench PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tvmpc_warnings(tvmpc_dds_bench)

  add_executable(tvmpc_dds_pingpong pingpong_bench.cpp)
  target_link_libraries(tvmpc_dds_pingpong PRIVATE tvmpc_dds)
  target_compile_definitions(tvmpc_dds_pingpong PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tvmpc_warnings(tvmpc_dds_pingpong)
endif()
