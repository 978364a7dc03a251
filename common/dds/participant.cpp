#include "common/dds/participant.hpp"

#include <string>

#include "common/dds/error.hpp"

namespace tvmpc::dds {

Participant::Participant(uint32_t domain_id) : domain_id_(domain_id) {
  // Cyclone's port mapping limits domain ids to 0..230; DDS_DOMAIN_DEFAULT would silently mean
  // "whatever the XML says", which hides configuration mistakes, so reject it explicitly.
  if (domain_id > kMaxDomainId) {
    throw DdsError("dds: create participant on domain " + std::to_string(domain_id) +
                       ": domain id must be in 0.." + std::to_string(kMaxDomainId),
                   DDS_RETCODE_BAD_PARAMETER);
  }
  entity_ = Entity(Check(dds_create_participant(domain_id, nullptr, nullptr),
                         "create participant on domain " + std::to_string(domain_id)));
}

}  // namespace tvmpc::dds
