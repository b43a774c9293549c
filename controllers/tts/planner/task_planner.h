#pragma once
// TTS's task planner (paper Sec. IV-A; issue 11 items 6-7), non-privileged: it reads the
// instruction, the scene's perceived nouns and, at every check, the perceived relation table
// (through relation::RelationMonitor), and issues subgoal triplets.
//
// - The instruction is parsed into goal relations (instruction_grammar.h).
// - The temporal graph masks the next candidates: from the current node, its row (successors),
//   looked through for up to `lookahead` steps over nodes the planner does not issue itself
//   (x, over, y), scale states; a triplet whose nouns the graph has never seen (an unseen
//   object) is not masked. If no masked candidate makes progress, every actionable triplet is
//   scored (logged: "graph row ... offers no way forward").
// - The generator (triplet_generator.h) picks the next subgoal from the candidates.
// - A subgoal is reached when the perceived table shows it; it then becomes the current node
//   and its pair a guard.
// - Guards (item 7): the latest validated relation of every pair touched by completed subgoals
//   (and the goal relations once the whole goal is perceived to hold). Every check re-evaluates
//   them; a violated guard relocalizes: the current node becomes the graph node consistent with
//   the current table, the generator forgets what it learnt from the scene, and the planner
//   replans.
// Every subgoal switch, reached subgoal, guard violation, relocalization and replan is returned
// as an event for the trace.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/tts/planner/instruction_grammar.h"
#include "controllers/tts/planner/relation_table.h"
#include "controllers/tts/planner/temporal_graph.h"
#include "controllers/tts/planner/triplet_generator.h"

namespace tts::planner {

struct PlannerOptions {
  // false: Table III's "w/o temporal graph" variant: every actionable triplet is a candidate.
  bool use_graph = true;
  int lookahead = 3;      // graph steps through non-issued nodes to reach candidates
  double settle_s = 3.0;  // balancing: the scale state must stay for this long before a decision
  // A placement (x on or in y, x not the gripper) counts as reached, and the goal as holding,
  // only at a check where the hand is open (Update's hand_open): while the hand still holds x
  // over y, a relation predictor reads "on" or "in" that the release may not give.
  bool placed_after_release = false;
  // A guard is violated only after this many checks in a row perceive its pair otherwise (a
  // check that does not perceive the pair neither confirms nor clears it): the relation
  // predictor's false "apart" while the arm passes over a box lasts a check or two, a knocked-over
  // stack stays.
  int guard_confirm_checks = 1;
};

class TaskPlanner {
 public:
  // `graph` may be null when !options.use_graph; it must outlive the planner.
  TaskPlanner(const PlannerOptions& options, std::unique_ptr<TripletGenerator> generator, const TemporalGraph* graph);

  // A new episode. Throws std::invalid_argument (ParseInstruction) if the instruction cannot be
  // read against the nouns.
  void Reset(const std::string& instruction, const std::vector<std::string>& nouns);
  // One check: the perceived table at time t_s and whether the hand is open (proprioception: the
  // measured opening; read only with placed_after_release). Returns the events of this check.
  std::vector<std::string> Update(const RelationTable& table, double t_s, bool hand_open = true);

  const std::optional<Triplet>& subgoal() const { return subgoal_; }
  bool goal_perceived() const { return goal_perceived_; }
  const std::vector<Triplet>& guards() const { return guards_; }
  const ParsedInstruction& instruction() const { return instruction_; }
  // The current graph node's triplet, "" when not localized (or without a graph).
  std::string current_node() const;
  // The candidates the graph allows from the current node (all actionable triplets without one).
  std::vector<Triplet> Candidates() const;
  int replans() const { return replans_; }
  int widenings() const { return widenings_; }

 private:
  void Relocalize(const RelationTable& table, const std::string& why, std::vector<std::string>* events);
  void AddGuard(const Triplet& t, const RelationTable& table);
  void DropGuardOn(const std::string& subject, const std::string& object);

  PlannerOptions options_;
  std::unique_ptr<TripletGenerator> generator_;
  const TemporalGraph* graph_;
  ParsedInstruction instruction_;
  std::vector<std::string> nouns_;
  std::vector<Triplet> actionable_;
  bool started_ = false;
  bool awaiting_release_ = false;  // placed_after_release: the subgoal perceived, the hand not yet open
  std::map<std::pair<std::string, std::string>, int> violated_checks_;  // per guarded pair, checks in a row
  int node_ = -1;
  std::optional<Triplet> subgoal_;
  std::vector<Triplet> guards_;
  bool goal_perceived_ = false;
  std::string last_scale_;
  double last_change_s_ = 0;
  int replans_ = 0, widenings_ = 0;
};

}  // namespace tts::planner
