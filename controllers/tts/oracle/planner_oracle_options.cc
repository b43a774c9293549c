#include "controllers/tts/oracle/planner_oracle_options.h"

namespace tts::controllers::oracle {

PlannerOracleOptions ReadPlannerOracleOptions(const config::ConfigNode& node) {
  PlannerOracleOptions o;
  config::ReadFields(node, &o);
  // The expert's own checks on its section.
  if (node.IsMap() && node.Has("expert")) o.expert = expert::ReadExpertOptions(node["expert"]);
  loop::CheckPlanningOptions(o.planning, node);
  return o;
}

}  // namespace tts::controllers::oracle
