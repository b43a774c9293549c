// FK and the Jacobian must not touch the heap once the output has its size (they run inside
// IK iterations and control loops). Eigen allocates through malloc, not operator new, so
// this binary interposes malloc itself (glibc: the real one is __libc_malloc) and counts
// calls while a counter is armed. Kept in its own binary so the interposition touches no
// other test.

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "robots/kinematics/kinematic_chain.h"
#include "tests/robots/kinematics/kinematics_test_util.h"

#ifdef __GLIBC__
extern "C" void* __libc_malloc(std::size_t size);
namespace {
thread_local bool g_counting = false;
thread_local long g_mallocs = 0;
}  // namespace
extern "C" void* malloc(std::size_t size) {
  if (g_counting) ++g_mallocs;
  return __libc_malloc(size);
}
#endif

namespace tts::robots {
namespace {

#ifdef __GLIBC__
// Number of malloc calls made by f.
template <typename F>
long CountMallocs(F&& f) {
  g_mallocs = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_mallocs;
}

TEST(KinematicChainMallocTest, CounterSeesEigenAllocations) {
  Eigen::VectorXd v;
  EXPECT_GE(CountMallocs([&] { v.resize(100); }), 1);
}

TEST(KinematicChainMallocTest, FkAndJacobianDoNotAllocate) {
  const KinematicChain chain(kinematics_test::Panda(), "panda_link0", "panda_tcp");
  std::mt19937_64 rng(1);
  const Eigen::VectorXd q = kinematics_test::RandomQ(chain, &rng);
  Matrix6Xd jacobian(6, chain.num_joints());
  std::vector<Eigen::Isometry3d> frames(static_cast<size_t>(chain.num_joints()));
  Eigen::Isometry3d base_T_tip;
  double sink = 0;
  const long mallocs = CountMallocs([&] {
    for (int k = 0; k < 100; ++k) {
      sink += chain.FK(q).translation().x();
      chain.Jacobian(q, &jacobian);
      chain.FKAndJacobian(q, &base_T_tip, &jacobian);
      chain.JointFrames(q, &frames);
      sink += jacobian(0, 0) + frames.back().translation().x();
    }
  });
  EXPECT_EQ(mallocs, 0);
  EXPECT_TRUE(std::isfinite(sink));
}
#endif

}  // namespace
}  // namespace tts::robots
