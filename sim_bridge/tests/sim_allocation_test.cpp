// Heap allocations of the simulator tick (counting operator new, tvmpc_allocation_counter).
// The bridge's own code (command validation/latching, sensor model, ground truth, contact and motor
// laws) must not allocate once the Simbody state is realized; Simbody's integrator step itself does
// allocate internally (CPodes work vectors), which is measured and printed, not hidden.
#include <cstdio>

#include <gtest/gtest.h>

#include "common/service/allocation_counter.hpp"
#include "sim_bridge/sim_core.hpp"
#include "sim_bridge/tests/sim_test_util.hpp"

namespace tvmpc::sim {
namespace {

TEST(SimAllocation, BridgeCodeDoesNotAllocateAfterWarmUp) {
  SimConfig c = testing::TestConfig();
  c.initial.pose = InitialPose::kStanding;
  c.imu.gyro_noise_std_rad_s = 0.01;
  SimCore sim(c, FlatTerrain(0.8));
  LowCmdInput cmd = testing::HoldCommand(Eigen::Vector3d(0.0, -0.8, 1.6), 60.0, 2.0);
  LowStateOutput ls;
  GroundTruthOutput gt;
  int64_t own = 0, step = 0;
  for (int k = 0; k < 400; ++k) {
    cmd.joints[1].q = -0.8 + 0.1 * (k % 10) / 10.0;  // a changing command, as from a controller
    const int64_t a0 = tvmpc::testing::AllocationCount();
    ASSERT_EQ(sim.Step(), StepStatus::kOk);
    sim.Sense(&ls);  // realizes the new state (Simbody)
    const int64_t a1 = tvmpc::testing::AllocationCount();
    sim.Sense(&ls);  // the same, state already realized: only the bridge's sensor model runs
    sim.GetGroundTruth(&gt);
    sim.SubmitCommand(cmd);
    const int64_t a2 = tvmpc::testing::AllocationCount();
    if (k >= 200) {  // after warm-up
      step += a1 - a0;
      own += a2 - a1;
    }
  }
  std::printf("allocations per tick after warm-up: Simbody step+realize %.1f, bridge code %.1f\n", step / 200.0,
              own / 200.0);
  EXPECT_EQ(own, 0);
}

}  // namespace
}  // namespace tvmpc::sim
