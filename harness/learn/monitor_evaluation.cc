#include "harness/learn/monitor_evaluation.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include "common/relations/vocabulary.h"
#include "harness/learn/ltp_examples.h"

namespace tts::learn {

namespace {

std::string FamilyOf(const std::string& scenario) {
  const size_t u = scenario.find('_');
  return u == std::string::npos ? scenario : scenario.substr(0, u);
}

struct Totals {
  long checks = 0;
  double measured_s = 0, modelled_s = 0;
};

}  // namespace

std::vector<size_t> PersistentTransitions(const std::vector<dataset::Transition>& transitions, int num_samples,
                                          int min_frames) {
  std::vector<size_t> out;
  for (size_t k = 0; k < transitions.size(); ++k) {
    const auto& tr = transitions[k];
    int until = num_samples;
    for (const auto& next : transitions) {
      if (next.subject == tr.subject && next.object == tr.object && next.frame_end > tr.frame_end) {
        until = std::min(until, next.frame_end);
      }
    }
    if (until - tr.frame_end >= min_frames) out.push_back(k);
  }
  return out;
}

std::vector<metrics::Table2Row> EvaluateMonitors(const std::vector<relation::RelationMonitor*>& monitors,
                                                 const std::vector<std::string>& files, const LtpEvalOptions& o) {
  const size_t M = monitors.size();
  std::vector<std::map<std::string, metrics::Table2Row>> rows(M);
  std::vector<std::map<std::string, Totals>> totals(M);
  for (const auto& file : files) {
    dataset::DatasetReader reader(file);
    int used = 0;
    for (const auto& demo : reader.demos()) {
      if (demo.spec.annotated) continue;  // trained on: never evaluated
      if (o.max_demos_per_file > 0 && used >= o.max_demos_per_file) break;
      ++used;
      const std::string family = FamilyOf(demo.spec.scenario);
      const auto labels = LabelMapOf(demo);
      const auto codes = GlobalCodes(reader.path(), demo);
      std::set<std::pair<std::string, std::string>> recorded;
      for (const auto& p : demo.spec.relation_pairs) recorded.insert({p.subject, p.object});
      perception::PerceptionStandIn perception({}, demo.spec.seed);
      for (auto* m : monitors) m->Reset();
      std::vector<std::vector<metrics::RelationEvent>> flags(M);
      dataset::Sample sample;
      for (int t = 0; t < demo.num_samples; t += o.check_every) {
        reader.ReadSample(demo, t, &sample);
        const auto frames = CameraFramesOf(demo, sample);
        std::vector<std::vector<perception::InstanceView>> per_view;
        for (const auto& f : frames) per_view.push_back(perception.Perceive(f, labels));
        for (size_t m = 0; m < M; ++m) {
          const relation::RelationCheck check = monitors[m]->Check(frames, per_view, sample.gripper_width_m);
          metrics::Table2Row& row = rows[m][family];
          Totals& tot = totals[m][family];
          ++tot.checks;
          tot.measured_s += check.measured_compute_s;
          tot.modelled_s += check.modelled_compute_s;
          row.verifier_calls += check.verifier_calls;
          for (size_t p = 0; p < demo.spec.relation_pairs.size(); ++p) {
            const auto& pair = demo.spec.relation_pairs[p];
            const int got = check.CodeOf(pair.subject, pair.object);
            const int truth = codes.at(sample.relations.at(p));
            if (got < 0) {
              ++row.unperceived_checks;
              continue;
            }
            ++row.pair_checks;
            if (got == truth) {
              ++row.pair_correct;
            } else {
              ++row.confusions[relations::Name(truth) + " -> " + relations::Name(got)];
            }
          }
          for (const auto& c : check.changes) {
            if (!recorded.count({c.subject, c.object})) continue;  // no true label to judge it by
            flags[m].push_back({c.subject, c.object, c.to, t / o.frame_rate_hz});
          }
        }
      }
      std::vector<metrics::RelationEvent> truth, persistent;
      for (const auto& tr : demo.transitions) {
        truth.push_back({tr.subject, tr.object, relations::Code(tr.relation_to), tr.frame_end / o.frame_rate_hz});
      }
      for (size_t k : PersistentTransitions(demo.transitions, demo.num_samples, o.check_every)) {
        persistent.push_back(truth[k]);
      }
      for (size_t m = 0; m < M; ++m) {
        metrics::Table2Row& row = rows[m][family];
        row.mode = monitors[m]->mode();
        row.family = family;
        ++row.rollouts;
        metrics::Accumulate(&row.changes, metrics::MatchChanges(truth, flags[m], o.early_s, o.late_s));
        const auto p = metrics::MatchChanges(persistent, flags[m], o.early_s, o.late_s);
        row.persistent_true_changes = std::max(row.persistent_true_changes, 0) + p.true_changes;
        row.persistent_detected += p.detected;
      }
    }
    std::cerr << "eval: " << file << ": " << used << " held-out demos\n";
  }
  std::vector<metrics::Table2Row> out;
  for (size_t m = 0; m < M; ++m) {
    metrics::Table2Row all;
    all.mode = monitors[m]->mode();
    all.family = "all";
    Totals all_tot;
    for (auto& [family, row] : rows[m]) {
      const Totals& tot = totals[m][family];
      row.compute_ms_per_check = tot.checks ? 1000.0 * tot.measured_s / tot.checks : 0.0;
      row.checks_per_rollout = row.rollouts ? static_cast<double>(tot.checks) / row.rollouts : 0;
      row.modelled_s_per_rollout = row.rollouts ? tot.modelled_s / row.rollouts : 0;
      all.rollouts += row.rollouts;
      all.pair_checks += row.pair_checks;
      all.pair_correct += row.pair_correct;
      all.unperceived_checks += row.unperceived_checks;
      all.verifier_calls += row.verifier_calls;
      all.persistent_true_changes = std::max(all.persistent_true_changes, 0) + row.persistent_true_changes;
      all.persistent_detected += row.persistent_detected;
      metrics::Accumulate(&all.changes, row.changes);
      for (const auto& [k, v] : row.confusions) all.confusions[k] += v;
      all_tot.checks += tot.checks;
      all_tot.measured_s += tot.measured_s;
      all_tot.modelled_s += tot.modelled_s;
      out.push_back(row);
    }
    all.compute_ms_per_check = all_tot.checks ? 1000.0 * all_tot.measured_s / all_tot.checks : 0.0;
    all.checks_per_rollout = all.rollouts ? static_cast<double>(all_tot.checks) / all.rollouts : 0;
    all.modelled_s_per_rollout = all.rollouts ? all_tot.modelled_s / all.rollouts : 0;
    out.push_back(all);
  }
  return out;
}

}  // namespace tts::learn
