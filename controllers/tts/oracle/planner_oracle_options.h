#pragma once
// Settings of `tts_planner_oracle` (controllers/configs/tts_planner_oracle.yaml documents
// every key): TTS's task planner with the privileged oracle skill executor.

#include <string>

#include "common/config/fields.h"
#include "controllers/expert/expert_options.h"
#include "controllers/tts/loop/planning_options.h"

namespace tts::controllers::oracle {

struct PlannerOracleOptions {
  // Its keys at the top level of the YAML. The relation monitor is the cascade (LTP flags, the
  // verifier confirms), as in the full TTS planner (issue 11 item 8), with the relation models
  // and graphs of the scale trials (ltp_trial.yaml): they read the left pan higher, and the
  // oracle skills can take a weight out, which the `tts` controller's policy cannot.
  loop::PlanningOptions planning = [] {
    loop::PlanningOptions p;
    p.relation_mode = "cascade";
    p.checkpoint = "controllers/checkpoints/ltp_trial.pt";
    p.verifier_checkpoint = "controllers/checkpoints/verifier_trial.pt";
    p.graphs.dsb = "controllers/checkpoints/graphs/trial/dsb_human_perceived.json";
    p.graphs.ss = "controllers/checkpoints/graphs/trial/ss_human_perceived.json";
    p.graphs.dpp = "controllers/checkpoints/graphs/trial/dpp_human_perceived.json";
    return p;
  }();
  expert::ExpertOptions expert;    // the oracle skills' motions (the expert's settings)
};

// Reads and checks the settings. Throws config::ConfigError naming the source and the key.
PlannerOracleOptions ReadPlannerOracleOptions(const config::ConfigNode& node);

template <class V>
void DescribeFields(PlannerOracleOptions& o, V& v) {
  loop::DescribePlanningFields(o.planning, v);
  v.Section("expert", o.expert);
}

}  // namespace tts::controllers::oracle
