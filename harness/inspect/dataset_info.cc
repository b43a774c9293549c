#include "harness/inspect/dataset_info.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "harness/inspect/dataset_input.h"
#include "harness/inspect/dataset_tracks.h"

namespace tts::inspect {

std::string TransitionTypeCount::Label() const {
  return "(" + subject + ", " + relation_from + " -> " + relation_to + ", " + object + ")";
}

DatasetInfo ReadDatasetInfo(const std::string& path, bool verify) {
  const dataset::DatasetReader reader = OpenDataset(path);
  DatasetInfo info;
  info.path = path;
  std::error_code ec;
  info.file_bytes = std::filesystem::file_size(path, ec);
  if (ec) info.file_bytes = 0;
  info.format_version = reader.format_version();
  info.record_every = RecordEvery(reader.env_args_json());
  if (info.record_every) info.frame_period_s = *info.record_every / kControlRateHz;
  info.attempts = GuardRead(path, "/data@attempts", [&] { return reader.DataAttr("attempts"); });
  info.failed_attempts = GuardRead(path, "/data@failed_attempts", [&] { return reader.DataAttr("failed_attempts"); });

  using TypeKey = std::tuple<std::string, std::string, std::string, std::string>;
  std::map<TypeKey, int> type_counts;
  std::map<std::string, size_t> scenario_index;
  struct ScenarioAcc {
    long transitions = 0;
  };
  std::vector<ScenarioAcc> scenario_acc;
  vision::TrackErrorAccumulator errors[2];
  ViewTrackSummary views[2];
  views[0].view = "third_person";
  views[1].view = "eye_in_hand";

  for (const dataset::DemoInfo& d : reader.demos()) {
    ++info.demos;
    (d.spec.embodiment == dataset::Embodiment::kRobot ? info.robot_demos : info.human_demos) += 1;
    if (d.spec.annotated) ++info.annotated_demos;
    info.frames += d.num_samples;
    const std::string size = std::to_string(d.spec.width) + "x" + std::to_string(d.spec.height);
    if (std::find(info.image_sizes.begin(), info.image_sizes.end(), size) == info.image_sizes.end())
      info.image_sizes.push_back(size);

    auto [it, added] = scenario_index.emplace(d.spec.scenario, info.scenarios.size());
    if (added) {
      info.scenarios.push_back({});
      info.scenarios.back().scenario = d.spec.scenario;
      scenario_acc.push_back({});
    }
    ScenarioSummary& s = info.scenarios[it->second];
    ++s.demos;
    s.frames += d.num_samples;
    scenario_acc[it->second].transitions += static_cast<long>(d.transitions.size());

    info.transitions += static_cast<long>(d.transitions.size());
    if (d.transitions.empty()) ++info.demos_without_transitions;
    for (const dataset::Transition& t : d.transitions)
      ++type_counts[{t.subject, t.relation_from, t.relation_to, t.object}];

    if (verify) {
      dataset::Sample sample;
      for (int t = 0; t < d.num_samples; ++t) {
        GuardRead(path, "/data/" + d.name, [&] { reader.ReadSample(d, t, &sample); });
        ++info.frames_verified;
      }
    }

    const std::string demo_path = "/data/" + d.name + "/tracks";
    const std::vector<dataset::SegmentTracks> tracks = GuardRead(path, demo_path, [&] { return reader.ReadTracks(d); });
    for (const dataset::SegmentTracks& st : tracks) {
      ++info.segments_with_tracks;
      const dataset::ViewTracks* v[2] = {&st.third_person, &st.eye_in_hand};
      for (int i = 0; i < 2; ++i) {
        const std::string where = demo_path + "/segment_" + std::to_string(st.transition) + "/" + views[i].view;
        GuardRead(path, where, [&] { errors[i].Add(GroundTruthTracks(*v[i]), TrackerTracks(*v[i])); });
        ++views[i].segments;
        views[i].points += v[i]->points;
      }
    }
  }

  for (size_t i = 0; i < info.scenarios.size(); ++i) {
    ScenarioSummary& s = info.scenarios[i];
    s.mean_frames = static_cast<double>(s.frames) / s.demos;
    s.mean_length_s = s.mean_frames * info.frame_period_s;
    s.mean_transitions = static_cast<double>(scenario_acc[i].transitions) / s.demos;
  }
  if (info.demos > 0) info.mean_transitions = static_cast<double>(info.transitions) / info.demos;
  for (const auto& [key, count] : type_counts)
    info.transition_types.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), count});
  std::stable_sort(info.transition_types.begin(), info.transition_types.end(),
                   [](const TransitionTypeCount& a, const TransitionTypeCount& b) { return a.count > b.count; });
  for (int i = 0; i < 2; ++i) {
    views[i].error = errors[i].Result();
    info.tracks.push_back(views[i]);
  }
  return info;
}

namespace {

std::string Format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

std::string Join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

// "123 frames (8.2 s)" or "123 frames" when the period is unknown.
std::string Length(double frames, double period_s) {
  std::string s = Format("%.1f frames", frames);
  if (period_s > 0) s += Format(" (%.1f s)", frames * period_s);
  return s;
}

}  // namespace

void WriteInfoText(const DatasetInfo& info, std::ostream& out, int top_transitions) {
  char line[512];
  auto row = [&](const char* key, const std::string& value) {
    std::snprintf(line, sizeof line, "%-16s %s\n", key, value.c_str());
    out << line;
  };
  row("file", info.path);
  row("size", Format("%.2f MB", static_cast<double>(info.file_bytes) / 1e6));
  row("format version", std::to_string(info.format_version));
  row("demos", std::to_string(info.demos) + " (robot " + std::to_string(info.robot_demos) + ", human " +
                   std::to_string(info.human_demos) + "; annotated " + std::to_string(info.annotated_demos) + ")");
  row("frames",
      std::to_string(info.frames) +
          (info.demos ? ", " + Length(static_cast<double>(info.frames) / info.demos, info.frame_period_s) + " per demo"
                      : std::string()));
  row("image size", info.image_sizes.empty() ? "-" : Join(info.image_sizes, ", ") + " (each view)");
  row("frame period", info.record_every ? Format("%.4f s", info.frame_period_s) + " (record_every " +
                                              std::to_string(*info.record_every) + " at 15 Hz)"
                                        : "unknown (no collection.record_every in /data@env_args): lengths in frames");
  if (info.frames_verified > 0) row("verified", std::to_string(info.frames_verified) + " frames read back whole");
  if (info.attempts || info.failed_attempts)
    row("attempts", (info.attempts ? std::to_string(*info.attempts) : "?") + " (" +
                        (info.failed_attempts ? std::to_string(*info.failed_attempts) : "?") + " failed)");

  out << "\n";
  std::snprintf(line, sizeof line, "%-20s %6s %8s %12s %10s %12s\n", "scenario", "demos", "frames", "mean frames",
                "mean s", "transitions");
  out << line;
  for (const ScenarioSummary& s : info.scenarios) {
    std::snprintf(line, sizeof line, "%-20s %6d %8ld %12.1f %10s %12.2f\n", s.scenario.c_str(), s.demos, s.frames,
                  s.mean_frames, info.frame_period_s > 0 ? Format("%.1f", s.mean_length_s).c_str() : "-",
                  s.mean_transitions);
    out << line;
  }

  out << "\n";
  row("transitions", std::to_string(info.transitions) + " (" + Format("%.2f", info.mean_transitions) + " per demo; " +
                         std::to_string(info.transition_types.size()) + " types; " +
                         std::to_string(info.demos_without_transitions) + " demos without)");
  const size_t shown = top_transitions < 0
                           ? info.transition_types.size()
                           : std::min(info.transition_types.size(), static_cast<size_t>(top_transitions));
  for (size_t i = 0; i < shown; ++i) {
    std::snprintf(line, sizeof line, "  %6d  %s\n", info.transition_types[i].count,
                  info.transition_types[i].Label().c_str());
    out << line;
  }
  if (shown < info.transition_types.size())
    out << "  ... " << info.transition_types.size() - shown << " more types (--top -1 or --json for all)\n";

  out << "\n";
  row("point tracks", std::to_string(info.segments_with_tracks) + " segments; LK tracker vs ground truth:");
  std::snprintf(line, sizeof line, "  %-14s %8s %8s %10s %9s %9s %7s %6s %10s\n", "view", "segments", "points",
                "median px", "mean px", "samples", "eligible", "lost", "lost frac");
  out << line;
  for (const ViewTrackSummary& v : info.tracks) {
    std::snprintf(line, sizeof line, "  %-14s %8d %8ld %10.3f %9.3f %9ld %7ld %6ld %10.3f\n", v.view.c_str(),
                  v.segments, v.points, v.error.median_px, v.error.mean_px, v.error.samples, v.error.eligible_points,
                  v.error.lost_points, v.error.lost_fraction);
    out << line;
  }
}

std::string InfoJson(const DatasetInfo& info) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["file"] = info.path;
  j["file_bytes"] = info.file_bytes;
  j["file_mb"] = static_cast<double>(info.file_bytes) / 1e6;
  j["format_version"] = info.format_version;
  j["demos"] = {{"total", info.demos},
                {"robot", info.robot_demos},
                {"human", info.human_demos},
                {"annotated", info.annotated_demos}};
  j["frames"] = info.frames;
  j["image_sizes"] = info.image_sizes;
  j["record_every"] = info.record_every ? ordered_json(*info.record_every) : ordered_json(nullptr);
  j["frame_period_s"] = info.record_every ? ordered_json(info.frame_period_s) : ordered_json(nullptr);
  j["attempts"] = info.attempts ? ordered_json(*info.attempts) : ordered_json(nullptr);
  j["failed_attempts"] = info.failed_attempts ? ordered_json(*info.failed_attempts) : ordered_json(nullptr);
  ordered_json scenarios = ordered_json::array();
  for (const ScenarioSummary& s : info.scenarios)
    scenarios.push_back({{"scenario", s.scenario},
                         {"demos", s.demos},
                         {"frames", s.frames},
                         {"mean_frames", s.mean_frames},
                         {"mean_length_s", info.record_every ? ordered_json(s.mean_length_s) : ordered_json(nullptr)},
                         {"mean_transitions", s.mean_transitions}});
  j["scenarios"] = scenarios;
  ordered_json types = ordered_json::array();
  for (const TransitionTypeCount& t : info.transition_types)
    types.push_back({{"subject", t.subject},
                     {"relation_from", t.relation_from},
                     {"relation_to", t.relation_to},
                     {"object", t.object},
                     {"count", t.count}});
  j["transitions"] = {{"total", info.transitions},
                      {"mean_per_demo", info.mean_transitions},
                      {"demos_without", info.demos_without_transitions},
                      {"types", types}};
  ordered_json views = ordered_json::object();
  for (const ViewTrackSummary& v : info.tracks)
    views[v.view] = {{"segments", v.segments},
                     {"points", v.points},
                     {"median_px", v.error.median_px},
                     {"mean_px", v.error.mean_px},
                     {"samples", v.error.samples},
                     {"eligible_points", v.error.eligible_points},
                     {"lost_points", v.error.lost_points},
                     {"lost_fraction", v.error.lost_fraction},
                     {"tracked_while_occluded", v.error.tracked_while_occluded}};
  j["tracks"] = {{"segments", info.segments_with_tracks}, {"views", views}};
  j["frames_verified"] = info.frames_verified;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace tts::inspect
