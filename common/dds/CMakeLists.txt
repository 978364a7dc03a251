# Typed DDS layer over the Cyclone C API, plus the readable message aliases (messages.hpp).
tvmpc_library(tvmpc_dds
  SOURCES messages.cpp error.cpp participant.cpp qos.cpp endpoint_status.cpp wait_set.cpp
  DEPS tvmpc_msgs CycloneDDS::ddsc)

tvmpc_test(tvmpc_dds_test SOURCES dds_test.cpp DEPS tvmpc_dds LABELS unit TIMEOUT 60)
