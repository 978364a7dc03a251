#pragma once
// Reads the `wbc:` section of configs/wbc.yaml into WbcSettings (keys in docs/wbc.md).
// Setup-time only: throws config::ConfigError naming the file and key.
#include "common/config/yaml_config.hpp"
#include "common/wbc/wbc_types.hpp"

namespace tvmpc::wbc {

WbcSettings ReadWbcSettings(const config::Node& section);

}  // namespace tvmpc::wbc
