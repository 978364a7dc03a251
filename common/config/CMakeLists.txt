# Strict typed YAML config reading (common/config).
tvmpc_library(tvmpc_config SOURCES yaml_config.cpp DEPS yaml-cpp)
tvmpc_test(config_tests SOURCES tests/yaml_config_test.cpp DEPS tvmpc_config LABELS unit TIMEOUT 60)
