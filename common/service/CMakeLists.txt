# Service skeleton shared by every executable: command line, logging, shutdown signal,
# loop statistics and the Diagnostics_ heartbeat.
tvmpc_library(tvmpc_service
  SOURCES log.cpp options.cpp shutdown_signal.cpp loop_stats.cpp heartbeat.cpp
  DEPS tvmpc_dds CLI11::CLI11)
target_compile_definitions(tvmpc_service PRIVATE TVMPC_SERVICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
