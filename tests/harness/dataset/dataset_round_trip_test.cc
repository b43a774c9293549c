// The dataset writer and reader: exact round trip, all-or-nothing demos, clear errors on
// damaged files.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include "harness/dataset/dataset_reader.h"
#include "harness/dataset/dataset_writer.h"

namespace tts::dataset {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 16;
constexpr int kH = 12;
constexpr int kFrames = 5;

fs::path TempDir() { return fs::temp_directory_path() / ("tts_dataset_test_" + std::to_string(::getpid())); }

fs::path TempPath(const std::string& name) {
  fs::create_directories(TempDir());
  return TempDir() / name;
}

class RemoveTempDir : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(TempDir()); }
};
const auto* const kRemoveTempDir = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

DemoSpec MakeSpec(Embodiment e, uint64_t seed) {
  DemoSpec s;
  s.scenario = e == Embodiment::kRobot ? "ss_seen" : "ss_unseen";
  s.seed = seed;
  s.embodiment = e;
  s.annotated = e == Embodiment::kRobot;
  s.width = kW;
  s.height = kH;
  s.object_names = {"red_block", "yellow_block", "green_block"};
  s.relation_pairs = {{"red_block", "yellow_block"}, {"gripper", "red_block"}};
  s.relation_vocabulary = {"none", "on", "grasped"};
  s.instances = {{"red_block", 5}, {"yellow_block", 6}, {"gripper", 2}};
  s.third_person_K = {kW, kH, 11.5, 12.5, 8.0, 6.0};
  s.eye_in_hand_K = {kW, kH, 9.0, 9.5, 7.5, 5.5};
  return s;
}

Eigen::Isometry3d Pose(double a, double x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, -x, 0.5 * x);
  return T;
}

// Known, distinct values per demo (k) and frame (t).
Sample MakeSample(const DemoSpec& spec, int k, int t) {
  Sample s;
  int view = 0;
  for (ViewImages* v : {&s.third_person, &s.eye_in_hand}) {
    v->rgb = robots::RgbImage(kW, kH);
    v->depth_m = robots::DepthImage(kW, kH);
    v->segmentation = robots::SegmentationImage(kW, kH);
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        for (int c = 0; c < 3; ++c)
          v->rgb.at(x, y, c) = static_cast<uint8_t>(x * 7 + y * 3 + c + t * 11 + k * 50 + view);
        v->depth_m.at(x, y) = 0.25f + 0.01f * x + 0.001f * y + 0.1f * t + k + view;
        v->segmentation.at(x, y) = static_cast<uint16_t>((x + y + t + view) % 4 + 1000 * k);
      }
    }
    v->world_T_cam = Pose(0.05 * t + view, 1.0 + k);
    ++view;
  }
  for (int j = 0; j < 7; ++j) {
    s.joint_pos_rad[j] = 0.1 * j + 0.01 * t + k;
    s.joint_vel_radps[j] = -0.2 * j + 0.03 * t;
  }
  s.base_T_tcp = Pose(0.1 * t + k, 0.3 + 0.01 * t);
  s.gripper_width_m = 0.08 - 0.01 * t;
  if (spec.embodiment == Embodiment::kRobot) s.action = Action{Pose(0.2 * t + 1, 0.4), 0.04 + 0.001 * t};
  for (size_t i = 0; i < spec.object_names.size(); ++i)
    s.world_T_objects.push_back(Pose(0.3 * i + 0.05 * t, 0.1 * i + t));
  s.relations = {t % 3, (t + k) % 3};
  return s;
}

std::vector<Transition> MakeTransitions(int k) {
  if (k == 1) return {};
  return {{1, 2, "gripper", "none", "grasped", "red_block"}, {3, 4, "red_block", "none", "on", "yellow_block"}};
}

ViewTracks MakeViewTracks(int frames, int points, float offset) {
  ViewTracks v;
  v.frames = frames;
  v.points = points;
  for (int q = 0; q < points; ++q) v.instance.push_back(static_cast<int8_t>(q % 2));
  for (int i = 0; i < frames * points; ++i) {
    v.gt_uv.push_back(offset + 0.5f * i);
    v.gt_uv.push_back(offset - 0.25f * i);
    v.lk_uv.push_back(offset + 0.5f * i + 0.125f);
    v.lk_uv.push_back(offset - 0.25f * i - 0.375f);
    v.gt_visible.push_back(static_cast<uint8_t>(i % 3 != 0));
    v.lk_tracked.push_back(static_cast<uint8_t>(i % 4 != 1));
  }
  return v;
}

// Tracks for the second transition only (the first has none), when there are transitions.
std::vector<SegmentTracks> MakeTracks(int k) {
  if (MakeTransitions(k).empty()) return {};
  SegmentTracks st;
  st.transition = 1;
  st.third_person = MakeViewTracks(2, 3, 10.0f);
  st.eye_in_hand = MakeViewTracks(2, 1, 20.0f);
  return {st};
}

void WriteDemo(DatasetWriter& w, const DemoSpec& spec, int k) {
  EXPECT_EQ(w.BeginDemo(spec), k);
  for (int t = 0; t < kFrames; ++t) w.AppendFrame(MakeSample(spec, k, t));
  w.EndDemo(MakeTransitions(k), MakeTracks(k));
}

fs::path WriteTwoDemos(const std::string& name) {
  const fs::path p = TempPath(name);
  DatasetWriter w(p.string(), R"({"scenario":"ss_seen"})");
  WriteDemo(w, MakeSpec(Embodiment::kRobot, 7), 0);
  WriteDemo(w, MakeSpec(Embodiment::kHuman, 8), 1);
  w.Close();
  return p;
}

void ExpectPoseEq(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  EXPECT_TRUE(a.isApprox(b, 1e-12)) << a.matrix() << "\nvs\n" << b.matrix();
}

TEST(DatasetRoundTrip, ReadsBackEverythingWritten) {
  const fs::path p = WriteTwoDemos("round_trip.h5");
  DatasetReader r(p.string());
  EXPECT_EQ(r.format_version(), kFormatVersion);
  EXPECT_EQ(r.env_args_json(), R"({"scenario":"ss_seen"})");
  ASSERT_EQ(r.demos().size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const DemoInfo& d = r.demos()[k];
    const DemoSpec want = MakeSpec(k == 0 ? Embodiment::kRobot : Embodiment::kHuman, 7 + k);
    EXPECT_EQ(d.name, "demo_" + std::to_string(k));
    EXPECT_EQ(d.index, k);
    EXPECT_EQ(d.num_samples, kFrames);
    EXPECT_EQ(d.spec.scenario, want.scenario);
    EXPECT_EQ(d.spec.seed, want.seed);
    EXPECT_EQ(d.spec.embodiment, want.embodiment);
    EXPECT_EQ(d.spec.annotated, want.annotated);
    EXPECT_EQ(d.spec.width, kW);
    EXPECT_EQ(d.spec.height, kH);
    EXPECT_EQ(d.spec.object_names, want.object_names);
    EXPECT_EQ(d.spec.relation_pairs, want.relation_pairs);
    EXPECT_EQ(d.spec.relation_vocabulary, want.relation_vocabulary);
    EXPECT_EQ(d.spec.instances, want.instances);
    for (auto [got, exp] :
         {std::pair{d.spec.third_person_K, want.third_person_K}, std::pair{d.spec.eye_in_hand_K, want.eye_in_hand_K}}) {
      EXPECT_EQ(got.width, exp.width);
      EXPECT_EQ(got.height, exp.height);
      EXPECT_EQ(got.fx, exp.fx);
      EXPECT_EQ(got.fy, exp.fy);
      EXPECT_EQ(got.cx, exp.cx);
      EXPECT_EQ(got.cy, exp.cy);
    }
    EXPECT_EQ(d.transitions, MakeTransitions(k));
    EXPECT_EQ(r.ReadTracks(d), MakeTracks(k));
    for (int t = 0; t < kFrames; ++t) {
      const Sample got = r.ReadSample(d, t);
      const Sample exp = MakeSample(want, k, t);
      EXPECT_EQ(got.third_person.rgb.data, exp.third_person.rgb.data);
      EXPECT_EQ(got.eye_in_hand.rgb.data, exp.eye_in_hand.rgb.data);
      // Depth is stored to 0.1 mm (docs/dataset.md, Storage).
      for (auto [g, e] : {std::pair{&got.third_person.depth_m, &exp.third_person.depth_m},
                          std::pair{&got.eye_in_hand.depth_m, &exp.eye_in_hand.depth_m}}) {
        ASSERT_EQ(g->data.size(), e->data.size());
        for (size_t i = 0; i < e->data.size(); ++i) ASSERT_NEAR(g->data[i], e->data[i], 5.1e-5) << i;
      }
      EXPECT_EQ(got.third_person.segmentation.data, exp.third_person.segmentation.data);
      EXPECT_EQ(got.eye_in_hand.segmentation.data, exp.eye_in_hand.segmentation.data);
      ExpectPoseEq(got.third_person.world_T_cam, exp.third_person.world_T_cam);
      ExpectPoseEq(got.eye_in_hand.world_T_cam, exp.eye_in_hand.world_T_cam);
      EXPECT_EQ(got.third_person.rgb.width, kW);
      EXPECT_EQ(got.third_person.rgb.height, kH);
      EXPECT_EQ(got.joint_pos_rad, exp.joint_pos_rad);
      EXPECT_EQ(got.joint_vel_radps, exp.joint_vel_radps);
      ExpectPoseEq(got.base_T_tcp, exp.base_T_tcp);
      EXPECT_EQ(got.gripper_width_m, exp.gripper_width_m);
      ASSERT_EQ(got.action.has_value(), exp.action.has_value());
      if (exp.action) {
        ExpectPoseEq(got.action->base_T_tcp_target, exp.action->base_T_tcp_target);
        EXPECT_EQ(got.action->gripper_width_m, exp.action->gripper_width_m);
      }
      ASSERT_EQ(got.world_T_objects.size(), exp.world_T_objects.size());
      for (size_t i = 0; i < exp.world_T_objects.size(); ++i)
        ExpectPoseEq(got.world_T_objects[i], exp.world_T_objects[i]);
      EXPECT_EQ(got.relations, exp.relations);
    }
    EXPECT_THROW(r.ReadSample(d, kFrames), std::out_of_range);
  }
}

TEST(DatasetRoundTrip, PartialDemoIsNotListedAndAppendDropsIt) {
  // What a kill mid-demo leaves: a data/demo_K.partial group (made here with the HDF5 C API,
  // as the writer itself never leaves one behind when it closes).
  const fs::path p = WriteTwoDemos("partial.h5");
  {
    hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    hid_t g = H5Gcreate2(f, "data/demo_2.partial", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(g, 0);
    H5Gclose(g);
    H5Fclose(f);
  }
  {
    DatasetReader r(p.string());
    ASSERT_EQ(r.demos().size(), 2u);
    EXPECT_EQ(r.demos()[1].name, "demo_1");
  }
  {
    DatasetWriter w(p.string(), "{}", DatasetWriter::Mode::kAppend);
    EXPECT_EQ(w.num_demos(), 2);
    WriteDemo(w, MakeSpec(Embodiment::kHuman, 3), 2);
  }
  DatasetReader r(p.string());
  ASSERT_EQ(r.demos().size(), 3u);
  EXPECT_EQ(r.demos()[2].spec.seed, 3u);
  EXPECT_EQ(r.demos()[2].num_samples, kFrames);
}

TEST(DatasetRoundTrip, AppendDemoFromCopiesADemoWhole) {
  // How a collection merges a worker's one-demo file into the main one.
  const fs::path src = WriteTwoDemos("merge_source.h5");
  const fs::path p = TempPath("merged.h5");
  {
    DatasetWriter w(p.string(), "{}");
    WriteDemo(w, MakeSpec(Embodiment::kHuman, 9), 0);
    EXPECT_EQ(w.AppendDemoFrom(src.string(), "demo_0", /*annotated=*/false), 1);
    w.SetDataAttr("attempts", 4);
    EXPECT_THROW(w.AppendDemoFrom(src.string(), "demo_7", false), std::runtime_error);
    EXPECT_THROW(w.AppendDemoFrom(TempPath("nope.h5").string(), "demo_0", false), std::runtime_error);
    EXPECT_EQ(w.num_demos(), 2);
  }
  DatasetReader r(p.string());
  ASSERT_EQ(r.demos().size(), 2u);
  const DemoInfo& d = r.demos()[1];
  EXPECT_EQ(d.name, "demo_1");
  EXPECT_EQ(d.spec.seed, 7u);
  EXPECT_FALSE(d.spec.annotated);  // overridden (the source's demo_0 is annotated)
  EXPECT_EQ(d.transitions, MakeTransitions(0));
  EXPECT_EQ(r.ReadTracks(d), MakeTracks(0));
  EXPECT_EQ(r.ReadSample(d, 3).third_person.rgb.data,
            MakeSample(MakeSpec(Embodiment::kRobot, 7), 0, 3).third_person.rgb.data);
  EXPECT_EQ(r.DataAttr("attempts"), std::optional<int64_t>(4));
  EXPECT_EQ(r.DataAttr("nothing"), std::nullopt);
}

TEST(DatasetRoundTrip, EndDemoRejectsTracksThatDoNotFitTheirSegment) {
  const fs::path p = TempPath("bad_tracks.h5");
  DatasetWriter w(p.string(), "{}");
  const DemoSpec spec = MakeSpec(Embodiment::kRobot, 1);
  w.BeginDemo(spec);
  for (int t = 0; t < kFrames; ++t) w.AppendFrame(MakeSample(spec, 0, t));
  std::vector<SegmentTracks> tracks = MakeTracks(0);
  tracks[0].third_person = MakeViewTracks(3, 3, 1.0f);  // the segment has 2 frames
  EXPECT_THROW(w.EndDemo(MakeTransitions(0), tracks), std::invalid_argument);
  tracks = MakeTracks(0);
  tracks[0].transition = 5;
  EXPECT_THROW(w.EndDemo(MakeTransitions(0), tracks), std::invalid_argument);
  EXPECT_TRUE(w.demo_open());
}

TEST(DatasetRoundTrip, AbortedDemoLeavesNothing) {
  const fs::path p = TempPath("aborted.h5");
  {
    DatasetWriter w(p.string(), "{}");
    WriteDemo(w, MakeSpec(Embodiment::kRobot, 1), 0);
    const DemoSpec spec = MakeSpec(Embodiment::kRobot, 2);
    w.BeginDemo(spec);
    w.AppendFrame(MakeSample(spec, 1, 0));
    w.AbortDemo();
    w.BeginDemo(spec);  // reuses K = 1
    w.AppendFrame(MakeSample(spec, 1, 0));
    // Destroyed with the demo open: dropped, not published.
  }
  DatasetReader r(p.string());
  ASSERT_EQ(r.demos().size(), 1u);
  EXPECT_EQ(r.demos()[0].name, "demo_0");
}

TEST(DatasetRoundTrip, AppendFrameRejectsMismatchedSample) {
  const fs::path p = TempPath("bad_sample.h5");
  DatasetWriter w(p.string(), "{}");
  const DemoSpec spec = MakeSpec(Embodiment::kHuman, 1);
  w.BeginDemo(spec);
  Sample s = MakeSample(spec, 0, 0);
  s.action = Action{};
  EXPECT_THROW(w.AppendFrame(s), std::invalid_argument);
  s = MakeSample(spec, 0, 0);
  s.eye_in_hand.rgb = robots::RgbImage(kW + 1, kH);
  EXPECT_THROW(w.AppendFrame(s), std::invalid_argument);
  s = MakeSample(spec, 0, 0);
  s.relations[0] = 3;
  EXPECT_THROW(w.AppendFrame(s), std::invalid_argument);
  EXPECT_EQ(w.frames_in_open_demo(), 0);
}

// EXPECT a runtime_error whose message names the file.
void ExpectClearError(const fs::path& p, bool read_all) {
  try {
    DatasetReader r(p.string());
    if (read_all) {
      for (const auto& d : r.demos()) {
        for (int t = 0; t < d.num_samples; ++t) r.ReadSample(d, t);
        r.ReadTracks(d);
      }
    }
    ADD_FAILURE() << "no error reading " << p;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST(DatasetErrors, MissingFile) { ExpectClearError(TempPath("does_not_exist.h5"), false); }

TEST(DatasetErrors, NotHdf5) {
  const fs::path p = TempPath("not_hdf5.h5");
  std::ofstream(p) << "this is not an HDF5 file\n";
  ExpectClearError(p, false);
}

TEST(DatasetErrors, TruncatedFile) {
  const fs::path p = WriteTwoDemos("to_truncate.h5");
  const fs::path cut = TempPath("truncated.h5");
  fs::copy_file(p, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(p) / 2);
  ExpectClearError(cut, true);
}

TEST(DatasetErrors, CorruptedBytes) {
  // Overwrite the middle of the file with garbage: either open or a read must fail cleanly
  // (or, if the bytes hit unused space, read something without crashing).
  const fs::path p = WriteTwoDemos("to_corrupt.h5");
  const auto size = fs::file_size(p);
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 3));
    const std::string junk(size / 3, '\xAB');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  try {
    DatasetReader r(p.string());
    for (const auto& d : r.demos())
      for (int t = 0; t < d.num_samples; ++t) r.ReadSample(d, t);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

// Found by fuzz/dataset_fuzzer.cc (fuzz/corpus/dataset/crash-*, timeout-*): libhdf5 1.10 trusts
// the global heap that holds every string, and looped forever on a free space of size 0,
// crashed on a string naming a heap object that does not exist, and read out of bounds on an
// object larger than its collection. The reader resolves strings itself, checked (h5_heap.h).
std::string Bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void Patch(const fs::path& p, size_t at, uint64_t value, int bytes) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(at));
  for (int i = 0; i < bytes; ++i) f.put(static_cast<char>((value >> (8 * i)) & 0xff));
}

uint64_t Le(const std::string& b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(b[at + i]);
  return v;
}

// Offsets (in the file) of the objects of the first global heap collection: index -> header.
std::map<unsigned, size_t> HeapObjects(const std::string& b, size_t* collection) {
  *collection = b.find("GCOL");
  EXPECT_NE(*collection, std::string::npos);
  std::map<unsigned, size_t> out;
  const size_t size = Le(b, *collection + 8, 8);
  for (size_t at = 16; size - at >= 16;) {
    const auto index = static_cast<unsigned>(Le(b, *collection + at, 2));
    out[index] = *collection + at;
    if (index == 0) break;
    at += 16 + ((Le(b, *collection + at + 8, 8) + 7) & ~uint64_t{7});
  }
  return out;
}

TEST(DatasetErrors, CorruptGlobalHeapIsRefusedNotTrusted) {
  const fs::path good = WriteTwoDemos("heap.h5");
  size_t collection = 0;
  const auto objects = HeapObjects(Bytes(good), &collection);
  ASSERT_TRUE(objects.count(0) && objects.count(1));
  auto copy = [&](const std::string& name) {
    const fs::path p = TempPath(name);
    fs::copy_file(good, p, fs::copy_options::overwrite_existing);
    return p;
  };
  // The free space (object 0) of size 0: libhdf5 looped forever.
  const fs::path free0 = copy("heap_free0.h5");
  Patch(free0, objects.at(0) + 8, 0, 8);
  ExpectClearError(free0, true);
  // Object 1 larger than the collection.
  const fs::path big = copy("heap_big.h5");
  Patch(big, objects.at(1) + 8, 1 << 20, 8);
  ExpectClearError(big, true);
  // A string naming an object the collection does not have: find each stored heap ID (length,
  // collection address, index) and point its index past the last object.
  const fs::path missing = copy("heap_missing.h5");
  const std::string b = Bytes(missing);
  std::string addr(8, '\0');
  for (int i = 0; i < 8; ++i) addr[i] = static_cast<char>((collection >> (8 * i)) & 0xff);
  int ids = 0;
  for (size_t at = b.find(addr); at != std::string::npos; at = b.find(addr, at + 1)) {
    if (at < 4 || at + 12 > b.size() || !objects.count(static_cast<unsigned>(Le(b, at + 8, 4)))) continue;
    Patch(missing, at + 8, 0x6c000002, 4);
    ++ids;
  }
  ASSERT_GT(ids, 0);
  ExpectClearError(missing, true);
  // The good file still reads whole.
  DatasetReader r(good.string());
  EXPECT_EQ(r.env_args_json(), R"({"scenario":"ss_seen"})");
  EXPECT_EQ(r.demos()[0].transitions, MakeTransitions(0));
}

// The depth datasets' scale-offset parameters as stored: element count N, class 1 (float), size
// 4, sign 0, byte order 0 (little-endian), each a little-endian uint32 after the scale type 0 and
// the decimals. A size the type does not have made libhdf5 1.10's decoder write past its buffer.
TEST(DatasetErrors, FilterParametersThatDisagreeWithTheTypeAreRefused) {
  const fs::path good = WriteTwoDemos("filters.h5");
  const fs::path bad = TempPath("filters_bad_size.h5");
  fs::copy_file(good, bad, fs::copy_options::overwrite_existing);
  const std::string b = Bytes(good);
  int patched = 0;
  for (size_t at = 8; at + 20 <= b.size(); ++at) {
    if (Le(b, at - 8, 4) != 0 || Le(b, at, 4) == 0 || Le(b, at + 4, 4) != 1 || Le(b, at + 8, 4) != 4 ||
        Le(b, at + 12, 4) != 0 || Le(b, at + 16, 4) != 0)
      continue;
    Patch(bad, at + 8, 0x6d657466, 4);
    ++patched;
  }
  ASSERT_GT(patched, 0);
  try {
    DatasetReader r(bad.string());
    for (const auto& d : r.demos())
      for (int t = 0; t < d.num_samples; ++t) r.ReadSample(d, t);
    ADD_FAILURE() << "no error reading " << bad;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad.string()), std::string::npos) << what;
    EXPECT_NE(what.find("depth"), std::string::npos) << what;
    EXPECT_NE(what.find("scale-offset"), std::string::npos) << what;
  }
  DatasetReader r(good.string());
  Sample s;
  for (const auto& d : r.demos()) r.ReadSample(d, 0, &s);
}

}  // namespace
}  // namespace tts::dataset
