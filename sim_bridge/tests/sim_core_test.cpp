// SimCore physics checks (in-process): free fall, settling, energy, standing, slopes, valley,
// determinism, command handling, sensors.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim_bridge/sim_core.hpp"
#include "sim_bridge/tests/sim_test_util.hpp"

namespace tvmpc::sim {
namespace {

using testing::HoldCommand;
using testing::TestConfig;

TEST(SimCore, StandsOnFlatGround) {
  SimConfig c = TestConfig();
  c.initial.pose = InitialPose::kStanding;
  SimCore sim(c, FlatTerrain(0.8));
  const LowCmdInput hold = HoldCommand(Eigen::Vector3d(0.0, -0.8, 1.6), 60.0, 2.0);
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  std::printf("initial height %.4f mass %.3f\n", gt.position_W.z(), sim.total_mass_kg());
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(sim.Step(hold), StepStatus::kOk) << k;
    if (k % 500 == 0) {
      sim.GetGroundTruth(&gt);
      std::printf("t=%.2f z=%.4f x=%.5f KE=%.4f contacts %d%d%d%d other %d\n", gt.sim_time_s, gt.position_W.z(),
                  gt.position_W.x(), gt.kinetic_energy_j, gt.foot_contact[0], gt.foot_contact[1],
                  gt.foot_contact[2], gt.foot_contact[3], gt.other_contacts);
    }
  }
  const IntegratorStats st = sim.integrator_stats();
  std::printf("steps %ld realizations %ld\n", static_cast<long>(st.steps_taken), static_cast<long>(st.realizations));
}

}  // namespace
}  // namespace tvmpc::sim
