#pragma once
// A typed data reader with allocation-free take operations for real-time loops.
//
// Samples are deserialised by Cyclone straight into a scratch batch owned by the reader
// (allocated once at construction), then copied out. Take*/WaitForData never throw and do not
// allocate in this wrapper.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "common/dds/endpoint_status.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"

namespace tvmpc::dds {

template <typename T>
class Reader {
 public:
  // batch = how many samples one dds_take moves (scratch size). Throws DdsError naming the topic.
  Reader(const Participant& participant, const Topic<T>& topic, const QosSettings& settings,
         size_t batch = 16)
      : topic_name_(topic.name()),
        entity_(Check(dds_create_reader(participant.handle(), topic.handle(), Qos(settings).get(),
                                        nullptr),
                      "create reader on '" + topic.name() + "'")),
        read_condition_(Check(dds_create_readcondition(entity_.handle(), DDS_ANY_STATE),
                              "create read condition on '" + topic.name() + "'")),
        waitset_(Check(dds_create_waitset(participant.handle()),
                       "create wait set for '" + topic.name() + "'")),
        batch_(batch == 0 ? 1 : batch),
        ptrs_(batch_.size()),
        infos_(batch_.size()) {
    for (size_t i = 0; i < batch_.size(); ++i) ptrs_[i] = &batch_[i];
    Check(dds_waitset_attach(waitset_.handle(), read_condition_.handle(), 0),
          "attach read condition of '" + topic.name() + "'");
  }

  // Takes every pending sample and copies the newest valid one to *out. Returns false (and
  // leaves *out untouched) if there was none.
  bool TakeLatest(T* out) {
    bool got = false;
    while (true) {
      const int n = TakeBatch(batch_.size());
      for (int i = n - 1; i >= 0; --i) {
        if (infos_[i].valid_data) {
          *out = batch_[i];
          last_source_stamp_ns_ = infos_[i].source_timestamp;
          got = true;
          break;
        }
      }
      if (n < static_cast<int>(batch_.size())) break;
    }
    return got;
  }

  // Takes up to `max` pending valid samples, oldest first, into out[0..). Returns the count.
  size_t TakeAll(T* out, size_t max) {
    size_t count = 0;
    while (count < max) {
      const size_t want = std::min(batch_.size(), max - count);
      const int n = TakeBatch(want);
      for (int i = 0; i < n; ++i) {
        if (!infos_[i].valid_data) continue;
        out[count++] = batch_[i];
        last_source_stamp_ns_ = infos_[i].source_timestamp;
      }
      if (n < static_cast<int>(want)) break;
    }
    return count;
  }

  // Takes every pending sample, oldest first, calling f(const T&) for each valid one.
  // Returns the number of valid samples. f must not throw.
  template <typename F>
  size_t TakeEach(F&& f) {
    size_t count = 0;
    while (true) {
      const int n = TakeBatch(batch_.size());
      for (int i = 0; i < n; ++i) {
        if (!infos_[i].valid_data) continue;
        last_source_stamp_ns_ = infos_[i].source_timestamp;
        f(static_cast<const T&>(batch_[i]));
        ++count;
      }
      if (n < static_cast<int>(batch_.size())) break;
    }
    return count;
  }

  // Blocks until at least one sample is pending (true) or timeout_ns passes (false).
  bool WaitForData(int64_t timeout_ns) {
    return dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout_ns) > 0;
  }

  // Discovery and health, read from DDS statuses (no listeners).
  int32_t matched_writers() const { return detail::MatchedWriters(entity_.handle()); }
  bool WaitForWriters(int32_t n, int64_t timeout_ns) const {
    return detail::WaitForCount(&detail::MatchedWriters, entity_.handle(), n, timeout_ns);
  }
  // Matched writers whose liveliness is currently asserted / currently lost (died, or a
  // kManualByTopic writer stopped asserting). A writer deleted cleanly leaves both counts.
  int32_t publisher_alive_count() const { return detail::AliveWriters(entity_.handle()); }
  int32_t publisher_not_alive_count() const { return detail::NotAliveWriters(entity_.handle()); }
  // Total number of deadline periods in which no sample arrived (requires a deadline QoS).
  int64_t deadline_missed_count() const {
    return detail::RequestedDeadlineMissed(entity_.handle());
  }
  int64_t incompatible_qos_count() const {
    return detail::RequestedIncompatibleQos(entity_.handle());
  }
  int64_t samples_lost_count() const { return detail::SamplesLost(entity_.handle()); }
  // Writer's source timestamp of the last sample taken [ns since epoch], 0 before the first.
  int64_t last_source_stamp_ns() const { return last_source_stamp_ns_; }

  dds_entity_t handle() const { return entity_.handle(); }
  // Condition that is triggered while samples are pending (for WaitSet).
  dds_entity_t read_condition() const { return read_condition_.handle(); }
  const std::string& topic_name() const { return topic_name_; }

 private:
  int TakeBatch(size_t max) {
    const dds_return_t n =
        dds_take(entity_.handle(), ptrs_.data(), infos_.data(), max, static_cast<uint32_t>(max));
    return n < 0 ? 0 : static_cast<int>(n);
  }

  std::string topic_name_;
  Entity entity_;
  Entity read_condition_;
  Entity waitset_;
  std::vector<T> batch_;
  std::vector<void*> ptrs_;
  std::vector<dds_sample_info_t> infos_;
  int64_t last_source_stamp_ns_ = 0;
};

}  // namespace tvmpc::dds
