// TvMpc::Update (linearize, discretize, condense, solve) and the heuristics allocate nothing after
// warm-up. malloc & co. are interposed in this test binary (glibc's __libc_* entry points) and
// counted while a flag is set; Eigen and operator new both end in malloc. Not available under
// AddressSanitizer, which owns malloc.
#include <cstddef>
#include <cstdlib>
#include <memory>

#include <gtest/gtest.h>

#include "common/mpc/heuristics.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/mpc/tv_mpc.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TVMPC_COUNT_MALLOC 0
#else
#define TVMPC_COUNT_MALLOC 1
#endif

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

// Break here in a debugger to see who allocates.
extern "C" __attribute__((noinline)) void TvmpcCountAllocation() {
  ++g_allocations;
  asm volatile("");
}

#if TVMPC_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);

void* malloc(std::size_t size) {
  if (g_counting) TvmpcCountAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (g_counting) TvmpcCountAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  if (g_counting) TvmpcCountAllocation();
  return __libc_realloc(ptr, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  if (g_counting) TvmpcCountAllocation();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  if (g_counting) TvmpcCountAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (g_counting) TvmpcCountAllocation();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* ptr) { __libc_free(ptr); }
}
#endif

namespace tvmpc::mpc {
namespace {

TEST(NoAllocation, UpdateAndHeuristicsAfterWarmUp) {
#if !TVMPC_COUNT_MALLOC
  GTEST_SKIP() << "malloc interposition is disabled under AddressSanitizer";
#else
  // The counter works at all (so a zero below means something).
  g_counting = true;
  void* probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations, 1);
  g_allocations = 0;

  TvMpcConfig config;
  TvMpc mpc(config);
  testing::TrotDriver driver(config.body, config.horizon, config.dt_s, Eigen::Vector3d(0.5, 0, 0),
                             0.5);
  PlannerInput input;
  PlannerOutput output;
  long in_update = 0;
  long in_prepare = 0;  // the walking heuristic (eq. 30) and the test's schedule helper
  int ok = 0;
  for (int step = 0; step < 60; ++step) {
    const bool measure = step >= 20;  // warm-up: one gait cycle and more
    g_allocations = 0;
    g_counting = measure;
    driver.Prepare(step, &input);
    g_counting = false;
    in_prepare += g_allocations;
    g_allocations = 0;
    g_counting = measure;
    const PlannerStatus status = mpc.Update(input, &output);
    g_counting = false;
    in_update += g_allocations;
    ok += status == PlannerStatus::kOk ? 1 : 0;
    driver.Advance(input, output);
  }
  EXPECT_EQ(ok, 60);
  EXPECT_EQ(in_prepare, 0) << "allocations in 40 heuristic/schedule fills after warm-up";
  EXPECT_EQ(in_update, 0) << "allocations in 40 updates after warm-up";
#endif
}

TEST(NoAllocation, LinearizeDiscretizeCondenseAndRollout) {
#if !TVMPC_COUNT_MALLOC
  GTEST_SKIP() << "malloc interposition is disabled under AddressSanitizer";
#else
  TvMpcConfig config;
  testing::TestGaitSpec spec;
  spec.pattern = testing::TestPattern::kTrot;
  testing::TestGait gait(spec);
  const State x = MakeState(config.body, Eigen::Vector3d(0, 0, 0.29), Eigen::Vector3d(0.3, 0, 0),
                            Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.5));
  HorizonSchedule schedule;
  gait.Fill(0.0, x, testing::FootholdCommand{}, config.horizon, config.dt_s, &schedule);
  Trajectory reference;
  WalkingHeuristic(config.body, testing::ToMeasured(config.body, x), LocomotionCommand{},
                   TerrainPlane(), BodyAlignment::kLevel, config.horizon, config.dt_s, &reference);
  int n = 0;
  int m = 0;
  CondensedQpSize(schedule, &n, &m);
  qp::Problem problem;
  problem.Resize(n, m);
  auto workspace = std::make_unique<CondensedQpWorkspace>();
  std::array<Input, kMaxHorizon> forces;
  std::array<State, kMaxHorizon + 1> states;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 20.0);
  g_allocations = 0;
  g_counting = true;
  const bool built =
      BuildCondensedQp(config.body, config.weights.StateDiagonal(), config.weights.force, schedule,
                       x, reference.data(), reference.data(), workspace.get(), &problem);
  RolloutCondensed(schedule, *workspace, x, u, forces.data(), states.data());
  g_counting = false;
  EXPECT_TRUE(built);
  EXPECT_EQ(g_allocations, 0);
#endif
}

}  // namespace
}  // namespace tvmpc::mpc
