#include "harness/learn/track_examples.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/relations/vocabulary.h"
#include "scenarios/scenario_spec.h"
#include "scenarios/task.h"

namespace tts::learn {

TrackSplit SplitOfDemo(int index, int num_demos, const track::TrackDataConfig& data) {
  if (index % data.test_every == data.test_every - 1) return TrackSplit::kTest;
  // The last validation_demos non-test demos of the file validate.
  int later_non_test = 0;
  for (int k = index + 1; k < num_demos; ++k) later_non_test += (k % data.test_every != data.test_every - 1);
  return later_non_test < data.validation_demos ? TrackSplit::kValidation : TrackSplit::kTrain;
}

std::string InstructionOf(const dataset::DatasetReader& reader, const dataset::DemoInfo& demo) {
  nlohmann::json env;
  try {
    env = nlohmann::json::parse(reader.env_args_json());
  } catch (const std::exception& e) {
    throw std::runtime_error(reader.path() + ": /data@env_args is not JSON (" + e.what() + ")");
  }
  if (!env.contains("scenario_yaml") || !env["scenario_yaml"].is_string()) {
    throw std::runtime_error(reader.path() + ": /data@env_args has no 'scenario_yaml' (the scenario text)");
  }
  const auto spec = scenarios::ParseScenario(env["scenario_yaml"].get<std::string>(),
                                             reader.path() + " (/data@env_args scenario_yaml)");
  return scenarios::Task(spec, demo.spec.seed).instruction();
}

std::string FamilyOf(const dataset::DemoInfo& demo) {
  const auto& s = demo.spec.scenario;
  return s.substr(0, s.find('_'));
}

namespace {

uint16_t SegIdOf(const dataset::DemoInfo& demo, const std::string& name, const std::string& where) {
  for (const auto& inst : demo.spec.instances) {
    if (inst.name == name) return inst.seg_id;
  }
  throw std::runtime_error(where + ": instance '" + name + "' of a transition is not in /relations@instances");
}

void FillView(const dataset::ViewImages& img, uint16_t id_x, uint16_t id_y, int px, const std::string& where,
              track::TrackViewInput* out) {
  if (img.rgb.width != px || img.rgb.height != px || img.segmentation.width != px) {
    throw std::runtime_error(where + ": images are " + std::to_string(img.rgb.width) + "x" +
                             std::to_string(img.rgb.height) + ", the track predictor takes " + std::to_string(px) +
                             "x" + std::to_string(px));
  }
  out->rgb = img.rgb.data;
  const size_t n = static_cast<size_t>(px) * px;
  out->mask_x.assign(n, 0);
  out->mask_y.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const uint16_t s = img.segmentation.data[i];
    out->mask_x[i] = s == id_x;
    out->mask_y[i] = s == id_y;
  }
}

}  // namespace

std::vector<track::TrackExample> ExtractTrackExamples(const dataset::DatasetReader& reader,
                                                      const dataset::DemoInfo& demo, const track::TrackConfig& config,
                                                      int demo_id) {
  const auto& net = config.network;
  const int H = net.horizon;
  const bool lk = config.data.source == "lk";
  const std::string where = reader.path() + ": /data/" + demo.name;
  const std::string instruction =
      net.conditioning == track::Conditioning::kLanguage ? InstructionOf(reader, demo) : std::string();
  std::vector<track::TrackExample> out;
  dataset::Sample sample;
  int sample_frame = -1;
  for (const auto& st : reader.ReadTracks(demo)) {
    const auto& tr = demo.transitions.at(st.transition);
    const uint16_t id_x = SegIdOf(demo, tr.subject, where), id_y = SegIdOf(demo, tr.object, where);
    const int L = tr.frame_end - tr.frame_start + 1;
    for (int l = 0; l + 1 < L; l += config.data.stride) {
      const int f = tr.frame_start + l;
      if (f != sample_frame) {
        reader.ReadSample(demo, f, &sample);
        sample_frame = f;
      }
      track::TrackExample ex;
      ex.demo = demo_id;
      ex.frame = f;
      ex.transition = st.transition;
      ex.input.relation_from = relations::Code(tr.relation_from);
      ex.input.relation_to = relations::Code(tr.relation_to);
      ex.input.instruction = instruction;
      int present_total = 0;
      for (int v = 0; v < track::kNumViews; ++v) {
        const dataset::ViewTracks& vt = v == 0 ? st.third_person : st.eye_in_hand;
        const auto& images = v == 0 ? sample.third_person : sample.eye_in_hand;
        auto& in = ex.input.views[v];
        FillView(images, id_x, id_y, net.image_px, where + "/obs/" + track::kViewNames[v] + "_rgb", &in);
        if (vt.frames != L) {
          throw std::runtime_error(where + "/tracks: segment of transition " + std::to_string(st.transition) + " has " +
                                   std::to_string(vt.frames) + " frames, its transition spans " + std::to_string(L));
        }
        const int Q = std::min(vt.points, net.max_points);
        const auto& src_uv = lk ? vt.lk_uv : vt.gt_uv;
        const auto& src_vis = lk ? vt.lk_tracked : vt.gt_visible;
        in.uv.resize(2 * Q);
        in.role.resize(Q);
        in.present.resize(Q);
        auto& t = ex.targets[v];
        t.uv.assign(static_cast<size_t>(Q) * H * 2, 0.0f);
        t.visible.assign(static_cast<size_t>(Q) * H, 0);
        t.valid.assign(static_cast<size_t>(Q) * H, 0);
        ex.prev_uv[v].assign(2 * Q, 0.0f);
        ex.prev_valid[v].assign(Q, 0);
        in.velocity.assign(2 * Q, 0.0f);
        in.velocity_known.assign(Q, 0);
        const int P = vt.points;
        for (int q = 0; q < Q; ++q) {
          const size_t now = static_cast<size_t>(l) * P + q;
          in.uv[2 * q] = src_uv[2 * now];
          in.uv[2 * q + 1] = src_uv[2 * now + 1];
          in.role[q] = vt.instance[q];
          in.present[q] = src_vis[now] != 0 && (!lk || vt.gt_visible[now] != 0);
          present_total += in.present[q];
          if (l > 0) {
            const size_t prev = static_cast<size_t>(l - 1) * P + q;
            ex.prev_uv[v][2 * q] = src_uv[2 * prev];
            ex.prev_uv[v][2 * q + 1] = src_uv[2 * prev + 1];
            ex.prev_valid[v][q] = src_vis[prev] != 0 && in.present[q];
            if (ex.prev_valid[v][q]) {
              in.velocity[2 * q] = in.uv[2 * q] - ex.prev_uv[v][2 * q];
              in.velocity[2 * q + 1] = in.uv[2 * q + 1] - ex.prev_uv[v][2 * q + 1];
              in.velocity_known[q] = 1;
            }
          }
          for (int k = 0; k < H; ++k) {
            const int lf = l + 1 + k;
            if (lf >= L) break;
            const size_t s = static_cast<size_t>(lf) * P + q;
            const size_t d = static_cast<size_t>(q) * H + k;
            t.uv[2 * d] = src_uv[2 * s];
            t.uv[2 * d + 1] = src_uv[2 * s + 1];
            t.visible[d] = src_vis[s] != 0;
            t.valid[d] = in.present[q];
          }
        }
      }
      if (present_total > 0) out.push_back(std::move(ex));
    }
  }
  return out;
}

TrackTrainingData LoadTrackTrainingData(const std::vector<std::string>& files, const track::TrackConfig& config,
                                        int max_demos) {
  TrackTrainingData data;
  int demo_id = 0;
  for (const auto& file : files) {
    const dataset::DatasetReader reader(file);
    const auto& demos = reader.demos();
    int n_train = 0, n_val = 0, read_train = 0;
    size_t ex_train = data.train.size(), ex_val = data.val.size();
    for (const auto& d : demos) {
      const TrackSplit split = SplitOfDemo(d.index, static_cast<int>(demos.size()), config.data);
      ++demo_id;
      if (split == TrackSplit::kTest) continue;
      if (split == TrackSplit::kTrain && max_demos > 0 && read_train >= max_demos) continue;
      auto ex = ExtractTrackExamples(reader, d, config, demo_id);
      auto& dst = split == TrackSplit::kTrain ? data.train : data.val;
      (split == TrackSplit::kTrain ? n_train : n_val)++;
      read_train += split == TrackSplit::kTrain;
      for (auto& e : ex) dst.push_back(std::move(e));
    }
    data.train_demos += n_train;
    data.val_demos += n_val;
    data.summary.push_back(file + ": " + std::to_string(n_train) + " train demos (" +
                           std::to_string(data.train.size() - ex_train) + " examples), " + std::to_string(n_val) +
                           " validation demos (" + std::to_string(data.val.size() - ex_val) + " examples)");
  }
  return data;
}

}  // namespace tts::learn
