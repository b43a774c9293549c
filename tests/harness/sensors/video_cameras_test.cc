// Real cameras through OpenCV VideoCapture, driven by video files: frames come out at the
// rig's output size by centre crop and uniform resize (what the rig's K describes), as RGB,
// world cameras at their calibrated pose and hand cameras posed through the mount callback;
// a file loops at its end; bad camera files and sources are refused naming the camera.

#include "harness/sensors/video_cameras.h"

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "common/config/yaml_config.h"

namespace tts::sensors {
namespace {

// A 320×240 video of `frames` frames: a red band in the 40 px on each side (outside the centre
// square), blue in the middle.
std::string WriteVideo(const std::string& name, int frames) {
  const std::string path = ::testing::TempDir() + name;
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(320, 240));
  EXPECT_TRUE(writer.isOpened());
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(255, 0, 0));  // BGR: blue
  frame(cv::Rect(0, 0, 40, 240)).setTo(cv::Scalar(0, 0, 255));
  frame(cv::Rect(280, 0, 40, 240)).setTo(cv::Scalar(0, 0, 255));
  for (int k = 0; k < frames; ++k) writer.write(frame);
  return path;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(VideoCameras, FramesAreCroppedResizedRgbWithTheRigsIntrinsicsAndPoses) {
  const std::string video = WriteVideo("video_cameras_test.avi", 5);
  const std::string file = WriteFile("video_cameras_test.yaml",
                                     "cameras: {width: 64, height: 64}\nsources:\n"
                                     "  third_person: " +
                                         video + "\n  eye_in_hand: " + video + "\n");
  VideoCameraRig rig = LoadVideoCameraRig(file);
  ASSERT_EQ(rig.rig.size(), 2u);
  Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();
  hand.translation() << 0.4, 0.1, 0.3;
  std::string asked;
  VideoCameras cameras(rig, [&](const std::string& mount) {
    asked = mount;
    return hand;
  });
  for (int k = 0; k < 12; ++k) {  // past the end of the 5-frame file: it loops
    const std::vector<robots::CameraFrame>& frames = cameras.Capture();
    ASSERT_EQ(frames.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      const robots::CameraFrame& f = frames[i];
      EXPECT_EQ(f.name, rig.rig[i].name);
      ASSERT_EQ(f.rgb.width, 64);
      ASSERT_EQ(f.rgb.height, 64);
      EXPECT_EQ(f.K.fx, rig.rig[i].K().fx);
      EXPECT_EQ(f.K.cx, rig.rig[i].K().cx);
      EXPECT_TRUE(f.depth_m.empty());
      // The red bands are cropped away; blue is channel 2 in RGB.
      for (int v : {2, 32, 61})
        for (int u : {2, 32, 61}) {
          EXPECT_GT(f.rgb.at(u, v, 2), 200) << u << "," << v;
          EXPECT_LT(f.rgb.at(u, v, 0), 60) << u << "," << v;
        }
    }
    EXPECT_TRUE(frames[0].world_T_cam.isApprox(rig.rig[0].mount_T_cam));
    EXPECT_TRUE(frames[1].world_T_cam.isApprox(hand * rig.rig[1].mount_T_cam));
  }
  EXPECT_EQ(asked, rig.rig[1].mount);
}

TEST(VideoCameras, BadCameraFilesAndSourcesAreRefusedNamingTheCamera) {
  const std::string video = WriteVideo("video_cameras_bad.avi", 2);
  auto error = [](const std::string& yaml) -> std::string {
    try {
      LoadVideoCameraRig(WriteFile("video_cameras_bad.yaml", yaml));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("sources: {third_person: " + video + "}\n").find("eye_in_hand"), std::string::npos);
  EXPECT_NE(error("sources: {third_person: a, eye_in_hand: b, side: c}\n").find("side"), std::string::npos);
  EXPECT_NE(error("sources: {third_person: a, eye_in_hand: b}\nlights: on\n").find("lights"), std::string::npos);
  VideoCameraRig rig = LoadVideoCameraRig(WriteFile(
      "video_cameras_missing.yaml", "sources: {third_person: " + video + ", eye_in_hand: /nonexistent.avi}\n"));
  try {
    VideoCameras cameras(rig, [](const std::string&) { return Eigen::Isometry3d::Identity(); });
    FAIL() << "opened a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("eye_in_hand"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::sensors
