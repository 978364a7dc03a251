// Solve() allocates nothing after construction: a counting global operator new in this test
// binary, armed around the calls, with the Result pre-sized to the problem.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "common/qp/solver.hpp"
#include "common/qp/tests/random_problems.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free on purpose; GCC cannot see that they replace each other.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace tvmpc::qp {
namespace {

// Counts allocations made by `f` (Eigen's aligned allocator goes through malloc directly, so
// Eigen's own runtime check is also armed for the Eigen side).
template <typename F>
long CountAllocations(F&& f) {
  g_allocations = 0;
  g_counting = true;
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  g_counting = false;
  return g_allocations.load();
}

Result PreSized(int n, int m) {
  Result r;
  r.x.resize(n);
  r.y.resize(m);
  r.z.resize(n);
  return r;
}

TEST(QpAllocation, SolveDoesNotAllocate) {
  std::mt19937 rng(17);
  testing::RandomProblemOptions o;
  o.n = 240;
  o.m = 300;
  o.num_equalities = 10;
  o.num_fixed = 12;
  o.duplicated_rows = 3;
  const Problem p = testing::RandomProblem(o, &rng);
  Solver solver(o.n, o.m);
  Result result = PreSized(o.n, o.m);
  Status status = Status::kInvalidInput;
  EXPECT_EQ(CountAllocations([&] { status = solver.Solve(p, &result); }), 0);
  ASSERT_EQ(status, Status::kOptimal);
  ASSERT_GT(result.iterations, 5);
  const WarmStart warm = solver.active_set();  // may allocate: outside the counted region
  EXPECT_EQ(CountAllocations([&] { status = solver.Solve(p, warm, &result); }), 0);
  EXPECT_EQ(status, Status::kOptimal);

  // Smaller problem in the same workspace, semidefinite (proximal) path, infeasible and invalid.
  testing::RandomProblemOptions s;
  s.n = 12;
  s.m = 8;
  s.bound_fraction = 1.0;
  Problem sd = testing::RandomProblem(s, &rng);
  sd.H.setZero();
  sd.H(0, 0) = 1.0;
  Result small = PreSized(s.n, s.m);
  EXPECT_EQ(CountAllocations([&] { status = solver.Solve(sd, &small); }), 0);
  EXPECT_EQ(status, Status::kOptimal);
  Problem bad = sd;
  bad.lb(0) = 2.0;
  bad.ub(0) = 1.0;
  EXPECT_EQ(CountAllocations([&] { status = solver.Solve(bad, &small); }), 0);
  EXPECT_EQ(status, Status::kInvalidInput);
  Problem infeasible = sd;
  infeasible.A.row(0) = infeasible.A.row(1);
  infeasible.lbA(0) = 1e3;
  infeasible.ubA(0) = kInfinity;
  infeasible.lbA(1) = -kInfinity;
  infeasible.ubA(1) = 0.0;
  EXPECT_EQ(CountAllocations([&] { status = solver.Solve(infeasible, &small); }), 0);
  EXPECT_EQ(status, Status::kInfeasible);
}

TEST(QpAllocation, CounterSeesAllocations) {
  // The hook is live: an allocation inside the counted region is seen.
  long count = CountAllocations([] {
    Eigen::internal::set_is_malloc_allowed(true);
    void* p = ::operator new(64);  // a direct call: not elidable like a new-expression
    ::operator delete(p);
  });
  EXPECT_EQ(count, 1);
}

}  // namespace
}  // namespace tvmpc::qp
