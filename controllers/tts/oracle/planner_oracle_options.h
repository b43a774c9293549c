#pragma once
// Settings of `tts_planner_oracle` (controllers/configs/tts_planner_oracle.yaml documents
// every key): TTS's task planner with the privileged oracle skill executor.

#include <string>

#include "common/config/fields.h"
#include "controllers/expert/expert_options.h"
#include "controllers/tts/perception/perception_stand_in.h"

namespace tts::controllers::oracle {

struct GraphFiles {
  std::string dsb = "controllers/checkpoints/graphs/dsb_human_perceived.json";
  std::string ss = "controllers/checkpoints/graphs/ss_human_perceived.json";
  std::string dpp = "controllers/checkpoints/graphs/dpp_human_perceived.json";
};

struct PlannerOracleOptions {
  // full: relation predictor + temporal graph + embedded generator + guards;
  // no_graph: every actionable triplet is a candidate (Table III "w/o temporal graph");
  // timer: no relation predictor, subgoals in goal order advance every timer_s (Table III
  // "w/o relation predictor").
  std::string variant = "full";
  // The relation monitor's Table II mode: only_ltp, cascade (LTP flags, the verifier
  // confirms) or only_verifier.
  std::string relation_mode = "only_ltp";
  std::string checkpoint = "controllers/checkpoints/ltp.pt";                // the LTP
  std::string verifier_checkpoint = "controllers/checkpoints/verifier.pt";  // cascade, only_verifier
  GraphFiles graphs;
  int check_every_steps = 5;              // a relation check every this many control steps
  int flag_window = 2;                    // checks the LTP's windowed argmax needs (only_ltp)
  int cascade_flag_window = 1;            // the same in cascade mode (the verifier filters false flags)
  int cascade_reject_backoff_checks = 3;  // cascade: a rejected change is not asked again for 3 checks (1 s)
  int lookahead = 3;                      // graph steps through non-issued nodes
  double settle_s = 3.0;                  // balancing: the scale state must stay this long before a decision
  double timer_s = 15.0;                  // variant timer: seconds per subgoal
  int torch_threads = 1;
  perception::PerceptionOptions perception;
  expert::ExpertOptions expert;  // the oracle skills' motions (the expert's settings)
};

// Reads and checks the settings. Throws config::ConfigError naming the source and the key.
PlannerOracleOptions ReadPlannerOracleOptions(const config::ConfigNode& node);

}  // namespace tts::controllers::oracle

namespace tts::perception {
template <class V>
void DescribeFields(PerceptionOptions& o, V& v) {
  v("mask_grow_px", o.mask_grow_px);
  v("miss_probability", o.miss_probability);
  v("swap_probability", o.swap_probability);
  v("min_pixels", o.min_pixels);
}
}  // namespace tts::perception

namespace tts::controllers::oracle {
template <class V>
void DescribeFields(GraphFiles& o, V& v) {
  v("dsb", o.dsb);
  v("ss", o.ss);
  v("dpp", o.dpp);
}
template <class V>
void DescribeFields(PlannerOracleOptions& o, V& v) {
  v("variant", o.variant);
  v("relation_mode", o.relation_mode);
  v("checkpoint", o.checkpoint);
  v("verifier_checkpoint", o.verifier_checkpoint);
  v.Section("graphs", o.graphs);
  v("check_every_steps", o.check_every_steps);
  v("flag_window", o.flag_window);
  v("cascade_flag_window", o.cascade_flag_window);
  v("cascade_reject_backoff_checks", o.cascade_reject_backoff_checks);
  v("lookahead", o.lookahead);
  v("settle_s", o.settle_s);
  v("timer_s", o.timer_s);
  v("torch_threads", o.torch_threads);
  v.Section("perception", o.perception);
  v.Section("expert", o.expert);
}
}  // namespace tts::controllers::oracle
