#include "harness/episode/event_queue.h"

#include <gtest/gtest.h>

namespace tts::episode {
namespace {

TEST(EventQueue, PopsByStepThenBySchedulingOrder) {
  EventQueue q;
  q.Schedule(16, EventKind::kControlStep);
  q.Schedule(0, EventKind::kProgressCheck);
  q.Schedule(16, EventKind::kPerturbation);
  q.Schedule(0, EventKind::kControlStep);
  EXPECT_EQ(q.Pop().kind, EventKind::kProgressCheck);
  EXPECT_EQ(q.Pop().kind, EventKind::kControlStep);
  const Event a = q.Pop(), b = q.Pop();
  EXPECT_EQ(a.step, 16);
  EXPECT_EQ(a.kind, EventKind::kControlStep);
  EXPECT_EQ(b.kind, EventKind::kPerturbation);
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace tts::episode
