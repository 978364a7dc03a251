#pragma once
// The one choke point that turns Cyclone C return codes into exceptions (setup paths only).

#include <stdexcept>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace tvmpc::dds {

// Thrown by setup-time DDS calls (creating participants, topics, readers, writers, QoS).
// what() names the operation and Cyclone's return-code text, e.g.
// "dds: create participant on domain 999: Bad Parameter (rc=-3)".
class DdsError : public std::runtime_error {
 public:
  DdsError(std::string message, dds_return_t rc) : std::runtime_error(std::move(message)), rc_(rc) {}
  dds_return_t rc() const { return rc_; }

 private:
  dds_return_t rc_;
};

// Returns rc unchanged when rc >= 0 (entity handles are positive), throws DdsError otherwise.
// `what` describes the operation. Never call from a real-time loop.
dds_return_t Check(dds_return_t rc, std::string_view what);

}  // namespace tvmpc::dds
