# Typed DDS layer over the Cyclone C API, plus the readable message aliases (messages.hpp).
tvmpc_library(tvmpc_dds
  SOURCES messages.cpp
  DEPS tvmpc_msgs CycloneDDS::ddsc)
