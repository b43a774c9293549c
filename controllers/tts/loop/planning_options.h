#pragma once
// Settings of TTS's task-planning side, shared by every controller that runs it (`tts`,
// `tts_planner_oracle`): the variant, the relation predictor's Table II mode and checkpoints,
// the temporal graphs, the check cadence and the perception stand-in. Their keys sit at the top
// level of each controller's YAML (controllers/configs/tts.yaml documents every key).

#include <string>

#include "common/config/fields.h"
#include "controllers/tts/perception/perception_stand_in.h"

namespace tts::controllers::loop {

struct GraphFiles {
  std::string dsb = "controllers/checkpoints/graphs/dsb_human_perceived.json";
  std::string ss = "controllers/checkpoints/graphs/ss_human_perceived.json";
  std::string dpp = "controllers/checkpoints/graphs/dpp_human_perceived.json";
};

struct PlanningOptions {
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
  // A placement (x on/in y) is reached, and the goal holds, only at a check with the hand open:
  // the measured opening above open_hand_m (planner/task_planner.h).
  bool placed_after_release = false;
  double open_hand_m = 0.07;
  // A guard is violated only once this many checks in a row perceive its pair otherwise.
  int guard_confirm_checks = 1;
  int torch_threads = 1;
  perception::PerceptionOptions perception;
};

// Checks read values; throws config::ConfigError naming `node`'s source and the key.
void CheckPlanningOptions(const PlanningOptions& o, const config::ConfigNode& node);

template <class V>
void DescribeFields(GraphFiles& o, V& v) {
  v("dsb", o.dsb);
  v("ss", o.ss);
  v("dpp", o.dpp);
}

// The planning keys, flat: a controller's DescribeFields calls this, then adds its own.
template <class V>
void DescribePlanningFields(PlanningOptions& o, V& v) {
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
  v("placed_after_release", o.placed_after_release);
  v("open_hand_m", o.open_hand_m);
  v("guard_confirm_checks", o.guard_confirm_checks);
  v("torch_threads", o.torch_threads);
  v.Section("perception", o.perception);
}

}  // namespace tts::controllers::loop

namespace tts::perception {
template <class V>
void DescribeFields(PerceptionOptions& o, V& v) {
  v("mask_grow_px", o.mask_grow_px);
  v("miss_probability", o.miss_probability);
  v("swap_probability", o.swap_probability);
  v("min_pixels", o.min_pixels);
}
}  // namespace tts::perception
