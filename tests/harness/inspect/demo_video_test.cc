// `tts dataset video`: which segment and relations a frame shows, the composed frame's tracks,
// the written video's frame count, and clear errors on bad files and demos.

#include "harness/inspect/demo_video.h"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "harness/dataset/dataset_reader.h"
#include "harness/inspect/dataset_input.h"
#include "tests/harness/inspect/synthetic_dataset.h"

namespace tts::inspect {
namespace {

namespace fs = std::filesystem;

const fs::path& Dataset() {
  static const fs::path p = testing::WriteSyntheticDataset("video.h5");
  return p;
}

TEST(CurrentTransition, IsTheSegmentStillRunning) {
  const dataset::DatasetReader r(Dataset().string());
  const dataset::DemoInfo& d = r.demos()[0];  // segments [0,2] [2,4] ... [10,12]
  EXPECT_EQ(CurrentTransition(d, 0), 0);
  EXPECT_EQ(CurrentTransition(d, 1), 0);
  EXPECT_EQ(CurrentTransition(d, 2), 0);  // the change of transition 0 happens here
  EXPECT_EQ(CurrentTransition(d, 3), 1);
  EXPECT_EQ(CurrentTransition(d, 12), 5);
  const dataset::DemoInfo& short_demo = r.demos()[2];  // 15 frames, changes up to frame 6
  EXPECT_EQ(CurrentTransition(short_demo, 10), -1);
  EXPECT_EQ(CurrentTransition(r.demos()[3], 0), -1);
  EXPECT_EQ(TransitionText(d.transitions[0]), "gripper: not_grasped -> grasped red_block");
}

TEST(CurrentRelations, SkipsApartAndNotGrasped) {
  const dataset::DatasetReader r(Dataset().string());
  const dataset::DemoInfo& d = r.demos()[0];
  EXPECT_TRUE(CurrentRelations(d, r.ReadSample(d, 0)).empty());
  EXPECT_EQ(CurrentRelations(d, r.ReadSample(d, 3)),
            (std::vector<relations::Triplet>{{"gripper", "grasped", "red_block"}}));
  EXPECT_EQ(CurrentRelations(d, r.ReadSample(d, 4)),
            (std::vector<relations::Triplet>{{"red_block", "on", "plate"}, {"gripper", "grasped", "red_block"}}));
  dataset::Sample bad = r.ReadSample(d, 0);
  bad.relations[1] = 9;
  EXPECT_THROW(CurrentRelations(d, bad), std::out_of_range);
}

// RGB at canvas pixel (x, y).
struct Rgb {
  int r, g, b;
};
Rgb At(const robots::RgbImage& im, int x, int y) { return {im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2)}; }
bool Cyan(Rgb c) { return c.r < 120 && c.g > 180 && c.b > 180; }
bool Magenta(Rgb c) { return c.r > 180 && c.g < 120 && c.b > 180; }
// Whether any pixel within `half` of (x, y) passes `is`.
template <typename Is>
bool Near(const robots::RgbImage& im, int x, int y, int half, Is is) {
  for (int yy = y - half; yy <= y + half; ++yy)
    for (int xx = x - half; xx <= x + half; ++xx)
      if (xx >= 0 && yy >= 0 && xx < im.width && yy < im.height && is(At(im, xx, yy))) return true;
  return false;
}

TEST(ComposeDemoFrame, DrawsTheTracksOfTheCurrentSegmentWhereTheyAre) {
  const dataset::DatasetReader r(Dataset().string());
  const dataset::DemoInfo& d = r.demos()[0];
  const std::vector<dataset::SegmentTracks> tracks = r.ReadTracks(d);
  VideoOptions o;
  o.scale = 3;
  constexpr int kBanner = 108;  // 5 text lines of 20 px + 8
  const robots::RgbImage f1 = ComposeDemoFrame(d, tracks, r.ReadSample(d, 1), 1, 2.0 / 15, o);
  EXPECT_EQ(f1.width, 2 * testing::kW * 3);
  EXPECT_EQ(f1.height, kBanner + testing::kH * 3);
  // Frame 1 of segment 0: subject point 0's ground truth at uv (6.5, 6.5) -> canvas
  // (6.5 * 3 - 0.5, banner + 6.5 * 3 - 0.5) = (19, 127): a hollow cyan circle of radius 3.
  EXPECT_TRUE(Near(f1, 19 + 3, 127, 1, Cyan));
  EXPECT_TRUE(Near(f1, 19 - 3, 127, 1, Cyan));
  EXPECT_FALSE(Cyan(At(f1, 19, 127)));
  // Its tracker position (9.5, 10.5) -> (28, 139): the head of the trail.
  EXPECT_TRUE(Cyan(At(f1, 28, 139)));
  // Object point 1, tracked in frame 1 at (16.5, 6.5) -> (49, 127): magenta head and circle.
  EXPECT_TRUE(Magenta(At(f1, 49, 127)));
  // The eye-in-hand view, offset by the first view's width: its subject point at (6.5, 6.5)
  // tracked at (7.1, 7.3) -> (96 + 20.8, 108 + 21.4).
  EXPECT_TRUE(Near(f1, 96 + 21, 129, 1, Cyan));
  // Frame 2: point 1 is lost while visible: no tracker mark, only the ground-truth circle.
  const robots::RgbImage f2 = ComposeDemoFrame(d, tracks, r.ReadSample(d, 2), 2, 2.0 / 15, o);
  EXPECT_FALSE(Magenta(At(f2, 52, 127)));
  EXPECT_TRUE(Near(f2, 52 + 3, 127, 1, Magenta));
  // Frame 3 is in segment 1, which has no tracks: nothing is drawn on the views.
  const robots::RgbImage f3 = ComposeDemoFrame(d, tracks, r.ReadSample(d, 3), 3, 2.0 / 15, o);
  for (int y = kBanner; y < f3.height; ++y)
    for (int x = 0; x < f3.width; ++x) ASSERT_FALSE(Cyan(At(f3, x, y)) || Magenta(At(f3, x, y))) << x << "," << y;
}

TEST(WriteDemoVideo, WritesEveryFrameAtTheCollectionRate) {
  const fs::path out = testing::TempPath("demo_0.mp4"), frames = testing::TempPath("frames");
  VideoOptions o;
  o.frames_dir = frames.string();
  o.frames_every = 5;
  const VideoSummary s = WriteDemoVideo(Dataset().string(), "0", out.string(), o);
  EXPECT_EQ(s.demo, "demo_0");
  EXPECT_EQ(s.frames, 13);
  EXPECT_TRUE(s.fps_known);
  EXPECT_DOUBLE_EQ(s.fps, 7.5);
  EXPECT_EQ(s.pngs, 3);
  for (const char* png : {"frame_00000.png", "frame_00005.png", "frame_00010.png"})
    EXPECT_TRUE(fs::exists(frames / png)) << png;
  cv::VideoCapture video(out.string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_NEAR(video.get(cv::CAP_PROP_FPS), 7.5, 1e-3);
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH)), s.width);
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_HEIGHT)), s.height);
  int read = 0;
  cv::Mat frame;
  while (video.read(frame)) ++read;
  EXPECT_EQ(read, 13);
  // "demo_K" names it too.
  EXPECT_EQ(WriteDemoVideo(Dataset().string(), "demo_3", testing::TempPath("demo_3.mp4").string()).frames, 5);
}

void ExpectInputError(const fs::path& file, const std::string& demo, const std::string& also = "") {
  const fs::path out = testing::TempPath("bad.mp4");
  try {
    WriteDemoVideo(file.string(), demo, out.string());
    ADD_FAILURE() << "no error on " << file << " demo " << demo;
  } catch (const DatasetInputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(also), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(WriteDemoVideo, BadDemoNamesTheDemosThere) {
  ExpectInputError(Dataset(), "7", "demo_0 .. demo_3");
  ExpectInputError(Dataset(), "x", "4 demos");
}

TEST(WriteDemoVideo, BadFilesAreInputErrorsNamingTheFile) {
  ExpectInputError(testing::TempPath("missing.h5"), "0");
  ExpectInputError(testing::NotHdf5("not_hdf5.h5"), "0");
  ExpectInputError(testing::TruncatedCopy(Dataset(), "video_cut.h5"), "0");
}

TEST(WriteDemoVideo, BadOptionsAreRefused) {
  VideoOptions o;
  o.scale = 0;
  EXPECT_THROW(WriteDemoVideo(Dataset().string(), "0", testing::TempPath("x.mp4").string(), o), std::invalid_argument);
}

}  // namespace
}  // namespace tts::inspect
