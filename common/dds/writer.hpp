#pragma once
// A typed data writer. Write() is real-time safe: no allocation by this wrapper, no throw.

#include "common/dds/endpoint_status.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"

namespace tvmpc::dds {

template <typename T>
class Writer {
 public:
  // Throws DdsError naming the topic if the writer cannot be created.
  Writer(const Participant& participant, const Topic<T>& topic, const QosSettings& settings)
      : topic_name_(topic.name()),
        entity_(Check(dds_create_writer(participant.handle(), topic.handle(), Qos(settings).get(),
                                        nullptr),
                      "create writer on '" + topic.name() + "'")) {}

  // Publishes one sample; false if Cyclone refused it (e.g. reliable writer blocked longer than
  // the profile's max blocking time).
  bool Write(const T& sample) { return dds_write(entity_.handle(), &sample) >= 0; }

  // For kManualByTopic liveliness: asserts liveliness without writing.
  bool AssertLiveliness() { return dds_assert_liveliness(entity_.handle()) >= 0; }

  // Blocks until every matched reliable reader acknowledged all samples, or timeout.
  bool WaitForAcks(int64_t timeout_ns) {
    return dds_wait_for_acks(entity_.handle(), timeout_ns) >= 0;
  }

  // Discovery: number of readers currently matched; WaitForReaders polls until >= n.
  int32_t matched_readers() const { return detail::MatchedReaders(entity_.handle()); }
  bool WaitForReaders(int32_t n, int64_t timeout_ns) const {
    return detail::WaitForCount(&detail::MatchedReaders, entity_.handle(), n, timeout_ns);
  }
  int64_t deadline_missed_count() const { return detail::OfferedDeadlineMissed(entity_.handle()); }
  int64_t incompatible_qos_count() const {
    return detail::OfferedIncompatibleQos(entity_.handle());
  }
  int64_t liveliness_lost_count() const { return detail::LivelinessLost(entity_.handle()); }

  dds_entity_t handle() const { return entity_.handle(); }
  const std::string& topic_name() const { return topic_name_; }

 private:
  std::string topic_name_;
  Entity entity_;
};

}  // namespace tvmpc::dds
