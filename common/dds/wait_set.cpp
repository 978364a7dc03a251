#include "common/dds/wait_set.hpp"

#include <string>

#include "common/dds/error.hpp"

namespace tvmpc::dds {

WaitSet::WaitSet(const Participant& participant)
    : waitset_(Check(dds_create_waitset(participant.handle()), "create wait set")),
      guard_(Check(dds_create_guardcondition(participant.handle()), "create guard condition")) {
  AttachCondition(guard_.handle(), kTriggerToken);
}

void WaitSet::AttachCondition(dds_entity_t condition, size_t token) {
  Check(dds_waitset_attach(waitset_.handle(), condition, static_cast<dds_attach_t>(token)),
        "attach condition with token " + std::to_string(token) + " to wait set");
  scratch_.resize(scratch_.size() + 1);
}

int WaitSet::Wait(int64_t timeout_ns, size_t* tokens, size_t max) {
  const dds_return_t n =
      dds_waitset_wait(waitset_.handle(), scratch_.data(), scratch_.size(), timeout_ns);
  if (n < 0) return -1;
  const size_t count = static_cast<size_t>(n) < scratch_.size() ? static_cast<size_t>(n)
                                                               : scratch_.size();
  for (size_t i = 0; i < count && i < max; ++i) {
    const size_t token = static_cast<size_t>(scratch_[i]);
    tokens[i] = token;
    if (token == kTriggerToken) dds_set_guardcondition(guard_.handle(), false);
  }
  return static_cast<int>(count);
}

void WaitSet::Trigger() { dds_set_guardcondition(guard_.handle(), true); }

}  // namespace tvmpc::dds
