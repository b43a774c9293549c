#include "harness/render/osmesa_context.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "harness/render/gl_api.h"

namespace tts::render {
namespace {

// Clears the context's own buffer to a grey level and waits for it.
void ClearTo(OsmesaContext& context, float grey) {
  context.MakeCurrent();
  const internal::GlApi& gl = internal::Gl();
  gl.glClearColor(grey, grey, grey, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glFinish();
  ASSERT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

bool AllPixelsAre(const OsmesaContext& context, uint8_t value) {
  const std::vector<uint8_t>& buffer = context.buffer();
  if (buffer.size() != static_cast<size_t>(context.width()) * context.height() * 4) return false;
  for (size_t i = 0; i < buffer.size(); i += 4) {
    if (buffer[i] != value || buffer[i + 1] != value || buffer[i + 2] != value) return false;
  }
  return true;
}

TEST(OsmesaContext, OffersModernOpenGl) {
  OsmesaContext context(8, 4);
  EXPECT_TRUE(context.IsCurrent());
  EXPECT_FALSE(context.gl_version().empty());
  EXPECT_GE(context.gl_version()[0], '3') << context.gl_version();
}

TEST(OsmesaContext, TwoContextsDrawIntoTheirOwnBuffers) {
  OsmesaContext a(8, 4);
  OsmesaContext b(5, 7);
  for (int round = 0; round < 3; ++round) {
    ClearTo(a, 1.0f);
    EXPECT_FALSE(b.IsCurrent());
    ClearTo(b, 0.0f);
    EXPECT_FALSE(a.IsCurrent());
    EXPECT_TRUE(AllPixelsAre(a, 255));
    EXPECT_TRUE(AllPixelsAre(b, 0));
  }
}

TEST(OsmesaContext, DestroyingTheCurrentContextLeavesNoneCurrent) {
  OsmesaContext kept(4, 4);
  {
    OsmesaContext temporary(4, 4);
    EXPECT_TRUE(temporary.IsCurrent());
  }
  EXPECT_FALSE(kept.IsCurrent());
  ClearTo(kept, 1.0f);
  EXPECT_TRUE(AllPixelsAre(kept, 255));
}

TEST(OsmesaContext, RejectsEmptyBuffer) { EXPECT_THROW(OsmesaContext(0, 4), std::runtime_error); }

}  // namespace
}  // namespace tts::render
