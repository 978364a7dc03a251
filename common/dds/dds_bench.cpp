// Figures for the DDS layer (printed, never asserted): cost of one Write + TakeLatest through
// Cyclone's in-process delivery per message type and profile, the LowCmd checksum, and JSON
// encoding/decoding as the probe does it. Run: build-*/common/dds/tvmpc_dds_bench

#include <benchmark/benchmark.h>

#include <cstdlib>

#include "common/dds/dds.hpp"
#include "common/dds/domain_id.hpp"
#include "common/dds/json_codec.hpp"
#include "common/dds/message_fields.hpp"

namespace tvmpc::dds {
namespace {

template <typename T>
void BM_WriteTakeLatest(benchmark::State& state) {
  setenv("CYCLONEDDS_URI", "file://" TVMPC_SOURCE_DIR "/configs/dds/loopback.xml", 0);
  Participant participant(UniqueDomainId("dds_bench"));
  Topic<T> topic(participant, "rt/bench/" + std::string(msg::MessageTraits<T>::kTopic));
  const QosSettings qos{static_cast<QosProfile>(state.range(0))};
  Writer<T> writer(participant, topic, qos);
  Reader<T> reader(participant, topic, qos);
  reader.WaitForWriters(1, DDS_SECS(5));
  T sample{};
  msg::FillDistinct(&sample);
  T out{};
  int64_t missed = 0;
  for (auto _ : state) {
    writer.Write(sample);
    if (!reader.TakeLatest(&out)) ++missed;
    benchmark::DoNotOptimize(out);
  }
  state.counters["missed"] = static_cast<double>(missed);
  state.SetLabel(ProfileName(qos.profile));
}
BENCHMARK_TEMPLATE(BM_WriteTakeLatest, msg::LowState)
    ->Arg(static_cast<int>(QosProfile::kState))->Arg(static_cast<int>(QosProfile::kLockstep));
BENCHMARK_TEMPLATE(BM_WriteTakeLatest, msg::LowCmd)
    ->Arg(static_cast<int>(QosProfile::kState))->Arg(static_cast<int>(QosProfile::kLockstep));
BENCHMARK_TEMPLATE(BM_WriteTakeLatest, msg::MpcPlan)
    ->Arg(static_cast<int>(QosProfile::kState))->Arg(static_cast<int>(QosProfile::kLockstep));

void BM_Checksum(benchmark::State& state) {
  msg::LowCmd cmd{};
  msg::FillDistinct(&cmd);
  for (auto _ : state) {
    benchmark::DoNotOptimize(msg::ComputeChecksum(cmd));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Checksum);

template <typename T>
void BM_JsonRoundTrip(benchmark::State& state) {
  T sample{};
  msg::FillDistinct(&sample);
  T out{};
  for (auto _ : state) {
    const std::string line = msg::ToJsonLine(sample);
    msg::FromJsonText(line, &out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK_TEMPLATE(BM_JsonRoundTrip, msg::LowState);
BENCHMARK_TEMPLATE(BM_JsonRoundTrip, msg::MpcPlan);

}  // namespace
}  // namespace tvmpc::dds

BENCHMARK_MAIN();
