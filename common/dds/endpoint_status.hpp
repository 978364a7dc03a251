#pragma once
// Listener-free status reads for readers and writers (non-template part of reader/writer.hpp).
// All return -1 if the handle is invalid. Never throw, never allocate.

#include <cstdint>

#include <dds/dds.h>

namespace tvmpc::dds::detail {

int32_t MatchedWriters(dds_entity_t reader);
int32_t AliveWriters(dds_entity_t reader);
int32_t NotAliveWriters(dds_entity_t reader);
int64_t RequestedDeadlineMissed(dds_entity_t reader);
int64_t RequestedIncompatibleQos(dds_entity_t reader);
int64_t SamplesLost(dds_entity_t reader);
int32_t MatchedReaders(dds_entity_t writer);
int64_t OfferedDeadlineMissed(dds_entity_t writer);
int64_t OfferedIncompatibleQos(dds_entity_t writer);
int64_t LivelinessLost(dds_entity_t writer);

// Polls `count(handle) >= n` every millisecond until true (returns true) or timeout.
bool WaitForCount(int32_t (*count)(dds_entity_t), dds_entity_t handle, int32_t n,
                  int64_t timeout_ns);

}  // namespace tvmpc::dds::detail
