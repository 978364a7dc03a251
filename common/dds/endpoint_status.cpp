#include "common/dds/endpoint_status.hpp"

namespace tvmpc::dds::detail {
namespace {

// Reads one field of a Cyclone status struct; -1 if the read fails (invalid handle).
template <typename Status, typename Field, typename Out = int64_t>
Out ReadStatus(dds_return_t (*get)(dds_entity_t, Status*), dds_entity_t handle,
               Field Status::*field) {
  Status status;
  if (get(handle, &status) < 0) return -1;
  return static_cast<Out>(status.*field);
}

}  // namespace

int32_t MatchedWriters(dds_entity_t reader) {
  return ReadStatus<dds_subscription_matched_status_t, uint32_t, int32_t>(
      &dds_get_subscription_matched_status, reader, &dds_subscription_matched_status_t::current_count);
}
int32_t AliveWriters(dds_entity_t reader) {
  return ReadStatus<dds_liveliness_changed_status_t, uint32_t, int32_t>(
      &dds_get_liveliness_changed_status, reader, &dds_liveliness_changed_status_t::alive_count);
}
int32_t NotAliveWriters(dds_entity_t reader) {
  return ReadStatus<dds_liveliness_changed_status_t, uint32_t, int32_t>(
      &dds_get_liveliness_changed_status, reader,
      &dds_liveliness_changed_status_t::not_alive_count);
}
int64_t RequestedDeadlineMissed(dds_entity_t reader) {
  return ReadStatus(&dds_get_requested_deadline_missed_status, reader,
                    &dds_requested_deadline_missed_status_t::total_count);
}
int64_t RequestedIncompatibleQos(dds_entity_t reader) {
  return ReadStatus(&dds_get_requested_incompatible_qos_status, reader,
                    &dds_requested_incompatible_qos_status_t::total_count);
}
int64_t SamplesLost(dds_entity_t reader) {
  return ReadStatus(&dds_get_sample_lost_status, reader, &dds_sample_lost_status_t::total_count);
}
int32_t MatchedReaders(dds_entity_t writer) {
  return ReadStatus<dds_publication_matched_status_t, uint32_t, int32_t>(
      &dds_get_publication_matched_status, writer, &dds_publication_matched_status_t::current_count);
}
int64_t OfferedDeadlineMissed(dds_entity_t writer) {
  return ReadStatus(&dds_get_offered_deadline_missed_status, writer,
                    &dds_offered_deadline_missed_status_t::total_count);
}
int64_t OfferedIncompatibleQos(dds_entity_t writer) {
  return ReadStatus(&dds_get_offered_incompatible_qos_status, writer,
                    &dds_offered_incompatible_qos_status_t::total_count);
}
int64_t LivelinessLost(dds_entity_t writer) {
  return ReadStatus(&dds_get_liveliness_lost_status, writer,
                    &dds_liveliness_lost_status_t::total_count);
}

bool WaitForCount(int32_t (*count)(dds_entity_t), dds_entity_t handle, int32_t n,
                  int64_t timeout_ns) {
  const dds_time_t deadline = dds_time() + timeout_ns;
  while (true) {
    if (count(handle) >= n) return true;
    if (dds_time() >= deadline) return false;
    dds_sleepfor(DDS_MSECS(1));
  }
}

}  // namespace tvmpc::dds::detail
