#pragma once
// Domain ids for tests and harnesses that must not disturb each other on one machine.

#include <unistd.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "common/dds/participant.hpp"

namespace tvmpc::dds {

// A domain id in 1..kMaxDomainId derived from `key` (e.g. the test's name) and this process's
// pid, so that concurrently running tests pick different domains (collisions are unlikely, not
// impossible: 230 ids). Domain 0 is never returned; it is the default of interactive runs.
inline uint32_t UniqueDomainId(std::string_view key) {
  const size_t h = std::hash<std::string_view>{}(key);
  const size_t mixed = h ^ (static_cast<size_t>(getpid()) * 2654435761u);
  return 1 + static_cast<uint32_t>(mixed % kMaxDomainId);
}

}  // namespace tvmpc::dds
