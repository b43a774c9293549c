#include "controllers/tts/loop/planning_options.h"

namespace tts::controllers::loop {

void CheckPlanningOptions(const PlanningOptions& o, const config::ConfigNode& node) {
  auto require = [&](bool ok, const std::string& key, const std::string& expected) {
    if (ok) return;
    if (node.IsMap() && node.Has(key)) node[key].Fail(expected);
    throw config::ConfigError(node.source() + ": key '" + key + "': expected " + expected);
  };
  require(o.variant == "full" || o.variant == "no_graph" || o.variant == "timer", "variant",
          "one of full, no_graph, timer");
  require(o.check_every_steps >= 1, "check_every_steps", "at least 1");
  require(o.relation_mode == "only_ltp" || o.relation_mode == "cascade" || o.relation_mode == "only_verifier",
          "relation_mode", "one of only_ltp, cascade, only_verifier");
  require(o.flag_window >= 1, "flag_window", "at least 1");
  require(o.cascade_flag_window >= 1, "cascade_flag_window", "at least 1");
  require(o.cascade_reject_backoff_checks >= 0, "cascade_reject_backoff_checks", "a whole number >= 0");
  require(o.lookahead >= 1, "lookahead", "at least 1");
  require(o.settle_s >= 0, "settle_s", "a number >= 0");
  require(o.timer_s > 0, "timer_s", "a positive number");
  require(o.open_hand_m >= 0 && o.open_hand_m <= 0.08, "open_hand_m", "a number in [0, 0.08] (m; the hand opens to 0.08)");
  require(o.guard_confirm_checks >= 1, "guard_confirm_checks", "a whole number >= 1");
  require(o.torch_threads >= 1, "torch_threads", "at least 1");
  require(!o.checkpoint.empty(), "checkpoint", "the LTP checkpoint's path");
}

}  // namespace tts::controllers::loop
