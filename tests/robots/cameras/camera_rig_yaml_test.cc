#include "robots/cameras/camera_rig_yaml.h"

#include <gtest/gtest.h>

#include "common/vision/camera_model.h"

namespace tts::robots {
namespace {

config::ConfigNode Yaml(const std::string& text) { return config::ConfigNode::Parse(text, "rig.yaml"); }

std::string ErrorOf(const std::string& text, std::vector<CameraSpec> base = DefaultCameraRig()) {
  try {
    ReadCameraRig(Yaml(text), std::move(base));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CropResizeIntrinsics, KeepsPixelsSquareForAnyOutputAspect) {
  const Intrinsics native = D435iNativeIntrinsics();
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{128, 128}, {1280, 720}, {640, 360}, {96, 128}}) {
    const Intrinsics K = CropResizeIntrinsics(native, w, h);
    EXPECT_EQ(K.width, w);
    EXPECT_EQ(K.height, h);
    EXPECT_DOUBLE_EQ(K.fx, K.fy) << w << "x" << h;
    EXPECT_NEAR(K.cx, w / 2.0, 1e-9);
    EXPECT_NEAR(K.cy, h / 2.0, 1e-9);
  }
  // 128x128 from 1280x720: the centred 720x720 window, scaled by 128/720.
  const Intrinsics K = CropResizeIntrinsics(native, 128, 128);
  EXPECT_NEAR(K.fx, 920.0 * 128 / 720, 1e-9);
  // The same native size is the native intrinsics.
  const Intrinsics same = CropResizeIntrinsics(native, 1280, 720);
  EXPECT_DOUBLE_EQ(same.fx, native.fx);
  EXPECT_DOUBLE_EQ(same.cx, native.cx);
  EXPECT_THROW(CropResizeIntrinsics(native, 0, 10), std::invalid_argument);
}

TEST(CropResizeIntrinsics, ARayLandsOnTheCroppedAndResizedPixel) {
  // A native pixel inside the crop window maps to (u - x0) * s in the output image.
  const Intrinsics native{1280, 720, 900.0, 910.0, 650.0, 355.0};
  const Intrinsics K = CropResizeIntrinsics(native, 128, 128);
  const Eigen::Vector3d p(0.05, -0.03, 1.0);  // camera frame
  const Eigen::Vector2d uv_native = vision::ProjectFromCamera(native, p);
  const Eigen::Vector2d uv = vision::ProjectFromCamera(K, p);
  const double s = 128.0 / 720, x0 = (1280 - 720) / 2.0;
  EXPECT_NEAR(uv.x(), (uv_native.x() - x0) * s, 1e-9);
  EXPECT_NEAR(uv.y(), uv_native.y() * s, 1e-9);
}

TEST(CameraRigYaml, ChangesTheNamedCameraAndKeepsTheRest) {
  const std::vector<CameraSpec> base = DefaultCameraRig(1280, 720);
  const std::vector<CameraSpec> rig = ReadCameraRig(Yaml(R"(
width: 128
height: 96
rig:
  - {name: third_person, pose: {position: [1.0, 0.0, 0.5], look_at: [0.5, 0.0, 0.0]}, far: 3.0}
)"),
                                                    base);
  ASSERT_EQ(rig.size(), 2u);
  EXPECT_EQ(rig[0].name, "third_person");
  EXPECT_TRUE(rig[0].mount_T_cam.translation().isApprox(Eigen::Vector3d(1.0, 0.0, 0.5)));
  EXPECT_TRUE(rig[0].mount_T_cam.isApprox(vision::LookAt({1.0, 0.0, 0.5}, {0.5, 0.0, 0.0})));
  EXPECT_DOUBLE_EQ(rig[0].far_m, 3.0);
  EXPECT_DOUBLE_EQ(rig[0].near_m, base[0].near_m);
  // The wrist camera is untouched but for the output size, which is every camera's.
  EXPECT_TRUE(rig[1].mount_T_cam.isApprox(base[1].mount_T_cam));
  EXPECT_EQ(rig[1].mount, kHandMount);
  for (const CameraSpec& c : rig) {
    EXPECT_EQ(c.width, 128);
    EXPECT_EQ(c.height, 96);
    EXPECT_DOUBLE_EQ(c.K().fx, c.K().fy);
  }
}

TEST(CameraRigYaml, AddsANewCameraWithRpyPoseAndOwnIntrinsics) {
  const std::vector<CameraSpec> rig = ReadCameraRig(Yaml(R"(
rig:
  - name: side
    mount: panda_link7
    pose: {position: [0.1, 0.0, 0.0], rpy: [0.0, 1.5707963268, 0.0]}
    intrinsics: {width: 640, height: 480, fx: 600, fy: 600, cx: 320, cy: 240}
    noise: {rgb_std: 2.5, depth_std_per_m2: 0.002, depth_edge_hole_probability: 0.3}
)"),
                                                    DefaultCameraRig());
  ASSERT_EQ(rig.size(), 3u);
  const CameraSpec& c = rig[2];
  EXPECT_EQ(c.mount, "panda_link7");
  EXPECT_EQ(c.native.width, 640);
  EXPECT_DOUBLE_EQ(c.noise.rgb_std, 2.5);
  EXPECT_TRUE(c.noise.any());
  EXPECT_NEAR((c.mount_T_cam.linear() * Eigen::Vector3d::UnitZ()).x(), 1.0, 1e-9);  // pitched +90°: z to +x
  EXPECT_EQ(c.width, 128);                                                          // the rig's output size
}

TEST(CameraRigYaml, BadRigsAreRefusedNamingTheKey) {
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, zoom: 2}").find("unknown key 'rig[0].zoom'"), std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: new_cam, pose: {position: [0, 0, 1], look_at: [0, 1, 0]}}").find("'mount'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, pose: {position: [0, 0, 1], look_at: [0, 0, 0], rpy: [0, 0, 0]}}")
                .find("rig[0].pose"),
            std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, pose: {position: [0, 0, 1], look_at: [0, 0, 0]}}")
                .find("not straight along up"),
            std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, intrinsics: d415}").find("rig[0].intrinsics"), std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, intrinsics: {width: 640, height: 480, fx: -1, fy: 1, cx: 1, "
                    "cy: 1}}")
                .find("rig[0].intrinsics.fx"),
            std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, near: 2.0, far: 1.0}").find("far > near"), std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, noise: {rgb_std: -1}}").find("rig[0].noise.rgb_std"),
            std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: a, mount: world, pose: {position: [0, 0, 1], look_at: [1, 0, 0]}, intrinsics: "
                    "d435i}\n  - {name: a, far: 2}")
                .find("not given twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf("width: 4").find("'width'"), std::string::npos);
  EXPECT_NE(ErrorOf("rig:\n  - {name: third_person, far: .nan}").find("finite"), std::string::npos);
  EXPECT_NE(ErrorOf("rig: 3").find("a list of cameras"), std::string::npos);
}

TEST(CameraRigYaml, JsonSpellsOutEveryValue) {
  const nlohmann::ordered_json j = CameraRigJson(DefaultCameraRig(128, 128));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["name"], "third_person");
  EXPECT_EQ(j[0]["mount"], "world");
  EXPECT_EQ(j[1]["mount"], "hand");
  EXPECT_EQ(j[0]["native"]["fx"], 920.0);
  EXPECT_EQ(j[0]["width"], 128);
  EXPECT_EQ(j[0]["mount_T_cam"].size(), 4u);
  EXPECT_EQ(j[0]["noise"]["rgb_std"], 0.0);
}

}  // namespace
}  // namespace tts::robots
