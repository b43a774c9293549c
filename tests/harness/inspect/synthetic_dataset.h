#pragma once
// A tiny dataset with known contents for the inspection tools' tests: four demos of a
// pick-and-place of two blocks onto a plate, 32x24 images with a moving red square.
//   demo_0  "pnp"  robot, annotated  13 frames  red then green: 6 transitions
//   demo_1  "pnp"  human             13 frames  green then red: 6 transitions
//   demo_2  "pnp2" robot             15 frames  red only: 3 transitions
//   demo_3  "pnp2" robot              5 frames  no transitions
// Hand-made tracks on demo_0 segment 0 and demo_1 segment 3 (HandTracks below).
// /data@env_args has collection.record_every = 2; /data@attempts = 6, @failed_attempts = 2.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness/dataset/dataset_writer.h"

namespace tts::inspect::testing {

namespace fs = std::filesystem;

inline constexpr int kW = 32;
inline constexpr int kH = 24;
inline constexpr int kRecordEvery = 2;

inline fs::path TempDir() { return fs::temp_directory_path() / ("tts_inspect_test_" + std::to_string(::getpid())); }
inline fs::path TempPath(const std::string& name) {
  fs::create_directories(TempDir());
  return TempDir() / name;
}

// TempDir() is removed when the test program ends (one registration per program).
class RemoveTempDir : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(TempDir()); }
};
inline const ::testing::Environment* const kRemoveTempDir = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

// Vocabulary codes.
enum Code { kApart = 0, kOn = 1, kNotGrasped = 2, kGrasped = 3 };

inline dataset::DemoSpec Spec(const std::string& scenario, dataset::Embodiment e, uint64_t seed, bool annotated) {
  dataset::DemoSpec s;
  s.scenario = scenario;
  s.seed = seed;
  s.embodiment = e;
  s.annotated = annotated;
  s.width = kW;
  s.height = kH;
  s.object_names = {"red_block", "green_block", "plate"};
  s.relation_pairs = {
      {"red_block", "plate"}, {"green_block", "plate"}, {"gripper", "red_block"}, {"gripper", "green_block"}};
  s.relation_vocabulary = {"apart", "on", "not_grasped", "grasped"};
  s.instances = {{"red_block", 5}, {"green_block", 6}, {"plate", 7}, {"gripper", 2}};
  s.third_person_K = {kW, kH, 30.0, 30.0, 16.0, 12.0};
  s.eye_in_hand_K = {kW, kH, 25.0, 25.0, 16.0, 12.0};
  return s;
}

// Where the red square's top-left corner is at frame t (it moves 1 px right per frame).
inline int RedX(int t) { return 2 + t; }
inline constexpr int kRedY = 4;
inline constexpr int kRedSize = 6;

inline dataset::Sample Frame(const dataset::DemoSpec& spec, int t, const std::vector<int>& relations) {
  dataset::Sample s;
  for (dataset::ViewImages* v : {&s.third_person, &s.eye_in_hand}) {
    v->rgb = robots::RgbImage(kW, kH);
    v->depth_m = robots::DepthImage(kW, kH);
    v->segmentation = robots::SegmentationImage(kW, kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const bool red = x >= RedX(t) && x < RedX(t) + kRedSize && y >= kRedY && y < kRedY + kRedSize;
        v->rgb.at(x, y, 0) = red ? 220 : 90;
        v->rgb.at(x, y, 1) = red ? 30 : 90;
        v->rgb.at(x, y, 2) = red ? 30 : 90;
        v->depth_m.at(x, y) = 1.0f;
        v->segmentation.at(x, y) = red ? 5 : 0;
      }
  }
  if (spec.embodiment == dataset::Embodiment::kRobot) s.action = dataset::Action{};
  s.world_T_objects.assign(spec.object_names.size(), Eigen::Isometry3d::Identity());
  s.relations = relations;
  return s;
}

using dataset::Transition;

// The transitions of placing `first` then `second` (or only `first` if second is empty) on
// the plate, 2 frames per segment.
inline std::vector<Transition> PlaceTransitions(const std::string& first, const std::string& second) {
  std::vector<Transition> out;
  int f = 0;
  for (const std::string& b : {first, second}) {
    if (b.empty()) continue;
    out.push_back({f, f + 2, "gripper", "not_grasped", "grasped", b});
    out.push_back({f + 2, f + 4, b, "apart", "on", "plate"});
    out.push_back({f + 4, f + 6, "gripper", "grasped", "not_grasped", b});
    f += 6;
  }
  return out;
}

// The relation table implied by the transitions at frame t (pair order of Spec).
inline std::vector<int> Table(const std::vector<Transition>& transitions, int t) {
  std::vector<int> codes = {kApart, kApart, kNotGrasped, kNotGrasped};
  const std::vector<std::string> vocab = {"apart", "on", "not_grasped", "grasped"};
  auto pair = [](const Transition& tr) {
    if (tr.subject == "red_block") return 0;
    if (tr.subject == "green_block") return 1;
    return tr.object == "red_block" ? 2 : 3;
  };
  for (const Transition& tr : transitions)
    if (tr.frame_end <= t)
      for (size_t c = 0; c < vocab.size(); ++c)
        if (vocab[c] == tr.relation_to) codes[pair(tr)] = static_cast<int>(c);
  return codes;
}

// Hand-made tracks of a 3-frame segment. Third person: 2 points (subject, object); point 0 is
// off by (3, 4) = 5 px in frames 1-2; point 1 exact in frame 1, lost in frame 2 while visible.
// Eye in hand: 1 subject point off by (0.6, 0.8) = 1 px in frames 1-2.
inline dataset::ViewTracks MakeViewTracks(int points, float du, float dv, bool lose_point_1) {
  dataset::ViewTracks v;
  v.frames = 3;
  v.points = points;
  for (int q = 0; q < points; ++q) v.instance.push_back(static_cast<int8_t>(q));
  for (int f = 0; f < 3; ++f)
    for (int q = 0; q < points; ++q) {
      const float u = 5.5f + f + 10.0f * q, vv = 6.5f;
      v.gt_uv.insert(v.gt_uv.end(), {u, vv});
      v.gt_visible.push_back(1);
      const bool off = q == 0 && f > 0;
      v.lk_uv.insert(v.lk_uv.end(), {u + (off ? du : 0.0f), vv + (off ? dv : 0.0f)});
      v.lk_tracked.push_back(!(lose_point_1 && q == 1 && f == 2));
    }
  return v;
}

inline dataset::SegmentTracks HandTracks(int transition) {
  dataset::SegmentTracks st;
  st.transition = transition;
  st.third_person = MakeViewTracks(2, 3.0f, 4.0f, true);
  st.eye_in_hand = MakeViewTracks(1, 0.6f, 0.8f, false);
  return st;
}

inline void WriteDemo(dataset::DatasetWriter& w, const dataset::DemoSpec& spec, int frames,
                      const std::vector<Transition>& transitions, const std::vector<dataset::SegmentTracks>& tracks) {
  w.BeginDemo(spec);
  for (int t = 0; t < frames; ++t) w.AppendFrame(Frame(spec, t, Table(transitions, t)));
  w.EndDemo(transitions, tracks);
}

inline std::string EnvArgs() {
  return R"({"collection":{"scenario":"pnp","record_every":)" + std::to_string(kRecordEvery) +
         R"(},"episodes_requested":4})";
}

inline fs::path WriteSyntheticDataset(const std::string& name) {
  const fs::path p = TempPath(name);
  dataset::DatasetWriter w(p.string(), EnvArgs());
  using dataset::Embodiment;
  WriteDemo(w, Spec("pnp", Embodiment::kRobot, 100, true), 13, PlaceTransitions("red_block", "green_block"),
            {HandTracks(0)});
  WriteDemo(w, Spec("pnp", Embodiment::kHuman, 101, false), 13, PlaceTransitions("green_block", "red_block"),
            {HandTracks(3)});
  WriteDemo(w, Spec("pnp2", Embodiment::kRobot, 102, false), 15, PlaceTransitions("red_block", ""), {});
  WriteDemo(w, Spec("pnp2", Embodiment::kRobot, 103, false), 5, {}, {});
  w.SetDataAttr("attempts", 6);
  w.SetDataAttr("failed_attempts", 2);
  w.Close();
  return p;
}

// Damaged copies of a good file.
inline fs::path TruncatedCopy(const fs::path& good, const std::string& name) {
  const fs::path p = TempPath(name);
  fs::copy_file(good, p, fs::copy_options::overwrite_existing);
  fs::resize_file(p, fs::file_size(good) / 2);
  return p;
}
inline fs::path NotHdf5(const std::string& name) {
  const fs::path p = TempPath(name);
  std::ofstream(p) << "not an HDF5 file\n";
  return p;
}

}  // namespace tts::inspect::testing
