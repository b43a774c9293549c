// `tts dataset info`'s numbers on a synthetic file with known contents, its text and JSON, and
// clear errors on bad files.

#include "harness/inspect/dataset_info.h"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/inspect/dataset_input.h"
#include "tests/harness/inspect/synthetic_dataset.h"

namespace tts::inspect {
namespace {

const DatasetInfo& Info() {
  static const DatasetInfo info = ReadDatasetInfo(testing::WriteSyntheticDataset("info.h5").string(), true);
  return info;
}

TEST(DatasetInfo, CountsDemosFramesAndSizes) {
  const DatasetInfo& i = Info();
  EXPECT_EQ(i.format_version, dataset::kFormatVersion);
  EXPECT_EQ(i.demos, 4);
  EXPECT_EQ(i.robot_demos, 3);
  EXPECT_EQ(i.human_demos, 1);
  EXPECT_EQ(i.annotated_demos, 1);
  EXPECT_EQ(i.frames, 13 + 13 + 15 + 5);
  EXPECT_EQ(i.frames_verified, 46);
  EXPECT_EQ(i.image_sizes, std::vector<std::string>{"32x24"});
  EXPECT_GT(i.file_bytes, 1000u);
  ASSERT_TRUE(i.record_every.has_value());
  EXPECT_EQ(*i.record_every, 2);
  EXPECT_DOUBLE_EQ(i.frame_period_s, 2.0 / 15.0);
  EXPECT_EQ(i.attempts, std::optional<int64_t>(6));
  EXPECT_EQ(i.failed_attempts, std::optional<int64_t>(2));
}

TEST(DatasetInfo, SummarisesEachScenario) {
  const DatasetInfo& i = Info();
  ASSERT_EQ(i.scenarios.size(), 2u);
  EXPECT_EQ(i.scenarios[0].scenario, "pnp");
  EXPECT_EQ(i.scenarios[0].demos, 2);
  EXPECT_EQ(i.scenarios[0].frames, 26);
  EXPECT_DOUBLE_EQ(i.scenarios[0].mean_frames, 13.0);
  EXPECT_NEAR(i.scenarios[0].mean_length_s, 13.0 * 2 / 15, 1e-12);
  EXPECT_DOUBLE_EQ(i.scenarios[0].mean_transitions, 6.0);
  EXPECT_EQ(i.scenarios[1].scenario, "pnp2");
  EXPECT_EQ(i.scenarios[1].demos, 2);
  EXPECT_DOUBLE_EQ(i.scenarios[1].mean_frames, 10.0);
  EXPECT_DOUBLE_EQ(i.scenarios[1].mean_transitions, 1.5);
}

TEST(DatasetInfo, CountsTransitionTypes) {
  const DatasetInfo& i = Info();
  EXPECT_EQ(i.transitions, 15);
  EXPECT_DOUBLE_EQ(i.mean_transitions, 15.0 / 4);
  EXPECT_EQ(i.demos_without_transitions, 1);
  ASSERT_EQ(i.transition_types.size(), 6u);
  // The red block's three steps happen in three demos, the green's in two: most frequent first.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(i.transition_types[k].count, 3) << i.transition_types[k].Label();
    EXPECT_NE(i.transition_types[k].Label().find("red_block"), std::string::npos);
  }
  for (int k = 3; k < 6; ++k) EXPECT_EQ(i.transition_types[k].count, 2) << i.transition_types[k].Label();
  bool found = false;
  for (const TransitionTypeCount& t : i.transition_types)
    found = found || (t.Label() == "(gripper, not_grasped -> grasped, red_block)" && t.count == 3);
  EXPECT_TRUE(found);
}

TEST(DatasetInfo, PoolsTrackErrorPerView) {
  const DatasetInfo& i = Info();
  EXPECT_EQ(i.segments_with_tracks, 2);
  ASSERT_EQ(i.tracks.size(), 2u);
  // Third person, per segment: errors 5, 5 (point 0) and 0 (point 1, frame 1); point 1 lost.
  const ViewTrackSummary& tp = i.tracks[0];
  EXPECT_EQ(tp.view, "third_person");
  EXPECT_EQ(tp.segments, 2);
  EXPECT_EQ(tp.points, 4);
  EXPECT_EQ(tp.error.samples, 6);
  EXPECT_NEAR(tp.error.median_px, 5.0, 1e-5);
  EXPECT_NEAR(tp.error.mean_px, 20.0 / 6, 1e-5);
  EXPECT_EQ(tp.error.eligible_points, 4);
  EXPECT_EQ(tp.error.lost_points, 2);
  EXPECT_DOUBLE_EQ(tp.error.lost_fraction, 0.5);
  const ViewTrackSummary& eih = i.tracks[1];
  EXPECT_EQ(eih.view, "eye_in_hand");
  EXPECT_EQ(eih.error.samples, 4);
  EXPECT_NEAR(eih.error.median_px, 1.0, 1e-5);
  EXPECT_EQ(eih.error.lost_points, 0);
  EXPECT_DOUBLE_EQ(eih.error.lost_fraction, 0.0);
}

TEST(DatasetInfo, TextShowsTheNumbers) {
  std::ostringstream s;
  WriteInfoText(Info(), s, 2);
  const std::string text = s.str();
  for (const char* want :
       {"4 (robot 3, human 1; annotated 1)", "32x24", "record_every 2 at 15 Hz", "6 (2 failed)", "pnp2",
        "15 (3.75 per demo; 6 types; 1 demos without)", "(gripper, not_grasped -> grasped, red_block)", "4 more types",
        "third_person", "eye_in_hand", "46 frames read back whole"})
    EXPECT_NE(text.find(want), std::string::npos) << want << "\n" << text;
}

TEST(DatasetInfo, JsonHasEveryField) {
  const nlohmann::json j = nlohmann::json::parse(InfoJson(Info()));
  EXPECT_EQ(j["demos"]["total"], 4);
  EXPECT_EQ(j["demos"]["human"], 1);
  EXPECT_EQ(j["frames"], 46);
  EXPECT_EQ(j["record_every"], 2);
  EXPECT_EQ(j["attempts"], 6);
  EXPECT_EQ(j["failed_attempts"], 2);
  EXPECT_EQ(j["scenarios"].size(), 2u);
  EXPECT_EQ(j["transitions"]["total"], 15);
  EXPECT_EQ(j["transitions"]["types"].size(), 6u);
  EXPECT_EQ(j["transitions"]["types"][0]["count"], 3);
  EXPECT_NEAR(j["tracks"]["views"]["third_person"]["median_px"].get<double>(), 5.0, 1e-5);
  EXPECT_DOUBLE_EQ(j["tracks"]["views"]["third_person"]["lost_fraction"].get<double>(), 0.5);
}

TEST(DatasetInfo, UnknownRecordEveryGivesFramesOnly) {
  EXPECT_EQ(RecordEvery("not json"), std::nullopt);
  EXPECT_EQ(RecordEvery(R"({"collection":{}})"), std::nullopt);
  EXPECT_EQ(RecordEvery(R"({"collection":{"record_every":0}})"), std::nullopt);
  EXPECT_EQ(RecordEvery(R"({"collection":{"record_every":3}})"), std::optional<int>(3));
  const auto p = testing::TempPath("no_env.h5");
  {
    dataset::DatasetWriter w(p.string(), "{}");
    const auto spec = testing::Spec("pnp", dataset::Embodiment::kRobot, 1, false);
    testing::WriteDemo(w, spec, 3, {}, {});
  }
  const DatasetInfo i = ReadDatasetInfo(p.string());
  EXPECT_FALSE(i.record_every.has_value());
  EXPECT_EQ(i.frame_period_s, 0.0);
  EXPECT_EQ(i.scenarios.at(0).mean_length_s, 0.0);
  EXPECT_FALSE(i.attempts.has_value());
  std::ostringstream s;
  WriteInfoText(i, s);
  EXPECT_NE(s.str().find("unknown"), std::string::npos) << s.str();
  EXPECT_TRUE(nlohmann::json::parse(InfoJson(i))["record_every"].is_null());
}

void ExpectInputError(const std::filesystem::path& p, bool verify) {
  try {
    ReadDatasetInfo(p.string(), verify);
    ADD_FAILURE() << "no error on " << p;
  } catch (const DatasetInputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(DatasetInfo, BadFilesAreInputErrorsNamingTheFile) {
  ExpectInputError(testing::TempPath("missing.h5"), false);
  ExpectInputError(testing::NotHdf5("not_hdf5.h5"), false);
  ExpectInputError(testing::TruncatedCopy(testing::WriteSyntheticDataset("info_good.h5"), "info_cut.h5"), false);
}

TEST(DatasetInfo, CorruptedBytesNeverCrash) {
  // Garbage over the middle third: either an input error naming the file, or (bytes in unused
  // space) a summary.
  const auto p = testing::WriteSyntheticDataset("info_corrupt.h5");
  const auto size = std::filesystem::file_size(p);
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 3));
    const std::string junk(size / 3, '\xAB');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  try {
    ReadDatasetInfo(p.string(), true);
  } catch (const DatasetInputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::inspect
