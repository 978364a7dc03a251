#pragma once
// Waits on several readers at once with a timeout (e.g. a WBC woken by body_state or mpc_plan).

#include <cstddef>
#include <vector>

#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"

namespace tvmpc::dds {

class WaitSet {
 public:
  // Throws DdsError if the wait set cannot be created.
  explicit WaitSet(const Participant& participant);

  // Attaches a reader (anything with read_condition(), i.e. Reader<T>) under the given token;
  // Wait reports that token when the reader has data. Setup only: throws DdsError.
  template <typename R>
  void Attach(const R& reader, size_t token) {
    AttachCondition(reader.read_condition(), token);
  }

  // Blocks until at least one attached reader has data or timeout_ns passes.
  // Writes up to `max` triggered tokens to `tokens` and returns how many triggered (0 on
  // timeout, -1 on error). Never throws or allocates.
  int Wait(int64_t timeout_ns, size_t* tokens, size_t max);

  // Wakes a Wait() in another thread (returns with the reserved token kTriggerToken).
  void Trigger();
  static constexpr size_t kTriggerToken = static_cast<size_t>(-1);

 private:
  void AttachCondition(dds_entity_t condition, size_t token);

  Entity waitset_;
  Entity guard_;
  std::vector<dds_attach_t> scratch_;
};

}  // namespace tvmpc::dds
