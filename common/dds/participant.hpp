#pragma once
// A DDS domain participant: the root of every other entity. Pass it explicitly to topics,
// readers and writers; there is no global participant.

#include <cstdint>

#include "common/dds/entity.hpp"

namespace tvmpc::dds {

// The network configuration comes from the XML named by CYCLONEDDS_URI, read when the first
// participant of a domain is created (see docs/architecture.md, "DDS layer").
// Largest domain id the default RTPS port mapping allows.
inline constexpr uint32_t kMaxDomainId = 230;

class Participant {
 public:
  // Throws DdsError naming the domain if the domain cannot be joined (e.g. domain_id > 230,
  // or a malformed CYCLONEDDS_URI file).
  explicit Participant(uint32_t domain_id);

  dds_entity_t handle() const { return entity_.handle(); }
  uint32_t domain_id() const { return domain_id_; }

 private:
  Entity entity_;
  uint32_t domain_id_ = 0;
};

}  // namespace tvmpc::dds
