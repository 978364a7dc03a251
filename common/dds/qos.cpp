#include "common/dds/qos.hpp"

#include <string>

#include "common/dds/error.hpp"

namespace tvmpc::dds {

QosSettings TopicQos(std::string_view topic_suffix, bool lockstep, bool for_writer) {
  QosSettings settings;
  const bool per_tick = topic_suffix == "low_state" || topic_suffix == "low_cmd" ||
                        topic_suffix == "body_state" || topic_suffix == "mpc_plan" ||
                        topic_suffix == "sim/ground_truth";
  if (per_tick) {
    settings.profile = lockstep ? QosProfile::kLockstep : QosProfile::kState;
  } else if (topic_suffix == "terrain" || topic_suffix == "high_cmd" || topic_suffix == "estop") {
    settings.profile = QosProfile::kLatched;
  } else if (topic_suffix == "diagnostics") {
    // Keyless topic shared by every process: keep enough history that no heartbeat is lost
    // between two takes of a slow reader.
    settings.profile = QosProfile::kCommand;
    settings.history_depth = 64;
  } else {
    settings.profile = QosProfile::kCommand;
  }
  if (for_writer) settings.liveliness_lease_ns = kDefaultWriterLeaseNs;
  return settings;
}

Qos::Qos(const QosSettings& settings) {
  if (settings.history_depth < 0) {
    throw DdsError("dds: QoS history_depth must be >= 0, got " +
                       std::to_string(settings.history_depth),
                   DDS_RETCODE_BAD_PARAMETER);
  }
  if (settings.deadline_ns < 0 || settings.liveliness_lease_ns < 0) {
    throw DdsError("dds: QoS deadline_ns and liveliness_lease_ns must be >= 0",
                   DDS_RETCODE_BAD_PARAMETER);
  }
  qos_ = dds_create_qos();
  int32_t depth = 1;
  switch (settings.profile) {
    case QosProfile::kState:
      dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      depth = 1;
      break;
    case QosProfile::kCommand:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      depth = 10;
      break;
    case QosProfile::kLockstep:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      depth = 64;
      break;
    case QosProfile::kLatched:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
      depth = 1;
      break;
  }
  if (settings.history_depth > 0) depth = settings.history_depth;
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  if (settings.profile == QosProfile::kLatched) {
    dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  dds_qset_deadline(qos_, settings.deadline_ns > 0 ? settings.deadline_ns : DDS_INFINITY);
  const dds_liveliness_kind_t kind = settings.liveliness == Liveliness::kManualByTopic
                                         ? DDS_LIVELINESS_MANUAL_BY_TOPIC
                                         : DDS_LIVELINESS_AUTOMATIC;
  dds_qset_liveliness(qos_, kind,
                      settings.liveliness_lease_ns > 0 ? settings.liveliness_lease_ns : DDS_INFINITY);
}

Qos::~Qos() { dds_delete_qos(qos_); }

const char* ProfileName(QosProfile profile) {
  switch (profile) {
    case QosProfile::kState: return "state";
    case QosProfile::kCommand: return "command";
    case QosProfile::kLockstep: return "lockstep";
    case QosProfile::kLatched: return "latched";
  }
  return "invalid";
}

}  // namespace tvmpc::dds
