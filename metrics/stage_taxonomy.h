#pragma once
// Which stage of a hierarchical controller an episode failed at, read from its trace (issue 13
// item 4): the trace holds the controller's subgoals and events and, for evaluation, the true
// relation changes of the world (harness/episode/trace_writer.h). Per subgoal the controller
// issued: did its triplet come to hold while it was active (per-subgoal success)? Per failed
// episode, the stage at fault, checked in this order:
//   error        the episode ended in an error (controller or physics exception)
//   planner      the controller gave up in its planner, issued no subgoal, or every subgoal it
//                issued came to hold and the goal still did not (the plan was wrong or ended)
//   relation     the active subgoal held for >= 2 s and the controller did not move on (a
//                missed change), or it moved on from a subgoal that did not hold (a false change)
//   perception   the controller reported its subgoal's instances unseen in both views
//                ("perception: ... not perceived") for most of the last subgoal's time
//   policy       the last subgoal's subject was never grasped: "policy: not reached" if the
//                gripper never came over it, else "grasp: over it, never grasped", with how the
//                hand last closed on it (the harness's grasp_start line): never, above it,
//                beside it, turned against its sides, or on it and lost it
//   policy       grasped, then released without the triplet holding ("policy: released off
//                target"), or still held at the time limit ("time-out: carrying")
// The track prior is an input of the policy: from a trace the two are not told apart.

#include <map>
#include <string>
#include <vector>

namespace tts::metrics {

struct SubgoalOutcome {
  std::string triplet;  // "(x, r, y)"
  bool achieved = false;
};

struct EpisodeStages {
  bool success = false;
  std::string outcome;  // the trace's outcome
  std::string stage;    // empty on success; else "planner", "relation", "perception", "policy", "grasp", "time-out", "error"
  std::string detail;   // one line: why
  std::vector<SubgoalOutcome> subgoals;
};

// Reads one trace (JSON lines). Throws std::runtime_error naming the file and line for a line
// that is not JSON or a trace without an outcome.
EpisodeStages AttributeStages(const std::string& trace_path);

struct StageTable {
  // (controller, scenario) -> stage -> count; "success" counts the successes.
  std::map<std::pair<std::string, std::string>, std::map<std::string, int>> stages;
  // (controller, scenario) -> subgoal relation ("on", "in", "apart") -> {achieved, issued}.
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::pair<int, int>>> subgoals;
  std::map<std::string, int> details;  // "stage: detail" -> count, over all episodes
  int traces = 0;
};

// Every DIR/<controller>/<scenario>/*.trace.jsonl under `dir`.
StageTable BuildStageTable(const std::string& dir);
// Markdown: the stage counts per cell, the per-subgoal success rates, the commonest details.
void WriteStageTable(const StageTable& table, std::ostream& out);

}  // namespace tts::metrics
