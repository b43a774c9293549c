#include "harness/learn/ltp_evaluation.h"

#include <chrono>
#include <iostream>
#include <map>

#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/change_flag.h"
#include "harness/learn/ltp_examples.h"

namespace tts::learn {

namespace {
std::string FamilyOf(const std::string& scenario) {
  const size_t u = scenario.find('_');
  return u == std::string::npos ? scenario : scenario.substr(0, u);
}
}  // namespace

DemoRun RunLtpOverDemo(relation::LtpPredictor& ltp, const dataset::DatasetReader& reader, const dataset::DemoInfo& demo,
                       const LtpEvalOptions& o) {
  const int R = static_cast<int>(relations::Vocabulary().size());
  DemoRun run;
  run.family = FamilyOf(demo.spec.scenario);
  const auto labels = LabelMapOf(demo);
  const auto codes = GlobalCodes(reader.path(), demo);
  perception::PerceptionStandIn perception({}, demo.spec.seed);
  relation::ChangeFlagger flagger(o.flag_window);
  dataset::Sample sample;
  for (int t = 0; t < demo.num_samples; t += o.check_every) {
    reader.ReadSample(demo, t, &sample);
    const auto frames = CameraFramesOf(demo, sample);
    const auto c0 = std::chrono::steady_clock::now();
    std::vector<std::vector<perception::InstanceView>> per_view;
    for (const auto& f : frames) per_view.push_back(perception.Perceive(f, labels));
    const auto input = relation::BuildLtpInput(frames, per_view, sample.gripper_width_m, ltp.config().features);
    const auto logits = ltp.Logits(input);
    run.compute_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    ++run.checks;
    const int n = input.size();
    for (size_t p = 0; p < demo.spec.relation_pairs.size(); ++p) {
      const auto& pair = demo.spec.relation_pairs[p];
      const int i = input.index_of(pair.subject), j = input.index_of(pair.object);
      if (i < 0 || j < 0) {
        ++run.unperceived_checks;
        continue;
      }
      const size_t off = (static_cast<size_t>(i) * n + j) * R;
      const int arg = relation::FeasibleArgmax(&logits[off], &input.feasible[off], R);
      ++run.pair_checks;
      const int truth = codes.at(sample.relations.at(p));
      if (arg == truth) {
        ++run.pair_correct;
      } else {
        ++run.confusions[relations::Name(truth) + " -> " + (arg < 0 ? std::string("none") : relations::Name(arg))];
      }
      if (arg < 0) continue;
      if (auto f = flagger.Observe(pair.subject, pair.object, arg)) {
        run.flags.push_back({t, t, f->subject, relations::Name(f->from), relations::Name(f->to), f->object});
      }
    }
  }
  return run;
}

std::vector<metrics::Table2Row> EvaluateLtp(relation::LtpPredictor& ltp, const std::vector<std::string>& files,
                                            const LtpEvalOptions& o) {
  std::map<std::string, metrics::Table2Row> rows;
  double compute_s = 0;
  long checks_total = 0;
  for (const auto& file : files) {
    dataset::DatasetReader reader(file);
    int used = 0;
    for (const auto& demo : reader.demos()) {
      if (demo.spec.annotated) continue;  // trained on: never evaluated
      if (o.max_demos_per_file > 0 && used >= o.max_demos_per_file) break;
      ++used;
      const DemoRun run = RunLtpOverDemo(ltp, reader, demo, o);
      metrics::Table2Row& row = rows[run.family];
      row.mode = "only_ltp";
      row.family = run.family;
      ++row.rollouts;
      row.pair_checks += run.pair_checks;
      row.pair_correct += run.pair_correct;
      row.unperceived_checks += run.unperceived_checks;
      row.checks_per_rollout += run.checks;
      for (const auto& [k, v] : run.confusions) row.confusions[k] += v;
      compute_s += run.compute_s;
      checks_total += run.checks;
      std::vector<metrics::RelationEvent> flags, truth;
      for (const auto& f : run.flags) {
        flags.push_back({f.subject, f.object, relations::Code(f.relation_to), f.frame_end / o.frame_rate_hz});
      }
      for (const auto& tr : demo.transitions) {
        truth.push_back({tr.subject, tr.object, relations::Code(tr.relation_to), tr.frame_end / o.frame_rate_hz});
      }
      metrics::Accumulate(&row.changes, metrics::MatchChanges(truth, flags, o.early_s, o.late_s));
    }
    std::cerr << "eval: " << file << ": " << used << " held-out demos\n";
  }
  std::vector<metrics::Table2Row> out;
  metrics::Table2Row all;
  all.mode = "only_ltp";
  all.family = "all";
  const double ms = checks_total ? 1000.0 * compute_s / checks_total : 0.0;
  for (auto& [family, row] : rows) {
    row.compute_ms_per_check = ms;
    row.checks_per_rollout = row.rollouts ? row.checks_per_rollout / row.rollouts : 0;
    all.rollouts += row.rollouts;
    all.pair_checks += row.pair_checks;
    all.pair_correct += row.pair_correct;
    all.unperceived_checks += row.unperceived_checks;
    metrics::Accumulate(&all.changes, row.changes);
    for (const auto& [k, v] : row.confusions) all.confusions[k] += v;
    out.push_back(row);
  }
  all.compute_ms_per_check = ms;
  all.checks_per_rollout = all.rollouts ? static_cast<double>(checks_total) / all.rollouts : 0;
  out.push_back(all);
  return out;
}

}  // namespace tts::learn
