#pragma once
// Named QoS profiles and the per-topic QoS table of the tvmpc bus.
//
// Compatibility rules to keep in mind (DDS request/offer): a reliable reader does not match a
// best-effort writer; a transient-local reader does not match a volatile writer; a reader
// requesting a deadline D only matches writers offering a deadline <= D; a reader's
// liveliness lease must be >= the writer's. Mismatches show up as
// Reader::incompatible_qos_count() / Writer::incompatible_qos_count() and no match.

#include <cstdint>
#include <string_view>

#include "common/dds/entity.hpp"

namespace tvmpc::dds {

enum class QosProfile {
  kState,     // best-effort, keep-last 1, volatile: periodic state where only the newest counts
  kCommand,   // reliable, keep-last 10, volatile: events that must all arrive
  kLockstep,  // reliable, keep-last 64, volatile: simulation lockstep, nothing may be dropped
  kLatched,   // reliable, keep-last 1, transient-local: late joiners get the last sample
};

enum class Liveliness { kAutomatic, kManualByTopic };

struct QosSettings {
  QosProfile profile = QosProfile::kState;
  int32_t history_depth = 0;        // 0 = the profile's depth
  int64_t deadline_ns = 0;          // 0 = no deadline (infinite)
  int64_t liveliness_lease_ns = 0;  // 0 = infinite lease
  Liveliness liveliness = Liveliness::kAutomatic;
};

// Liveliness lease every tvmpc writer offers by default (automatic): a reader sees
// publisher_alive_count() drop this long after a publishing process dies.
inline constexpr int64_t kDefaultWriterLeaseNs = 1'000'000'000;

// The QoS the bus uses for a topic (suffix as in msg::topic, e.g. "low_state").
// lockstep = true turns the per-tick topics (low_state, low_cmd, body_state, mpc_plan,
// sim/ground_truth) into kLockstep so that no tick is lost. `for_writer` adds the default
// writer liveliness lease. Unknown topics get kCommand.
QosSettings TopicQos(std::string_view topic_suffix, bool lockstep, bool for_writer);

// Owns a dds_qos_t built from settings. Throws DdsError on invalid settings (negative depth).
class Qos {
 public:
  explicit Qos(const QosSettings& settings);
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_ = nullptr;
};

const char* ProfileName(QosProfile profile);

}  // namespace tvmpc::dds
