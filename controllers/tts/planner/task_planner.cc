#include "controllers/tts/planner/task_planner.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "common/relations/vocabulary.h"

namespace tts::planner {

namespace rel = relations;

TaskPlanner::TaskPlanner(const PlannerOptions& options, std::unique_ptr<TripletGenerator> generator,
                         const TemporalGraph* graph)
    : options_(options), generator_(std::move(generator)), graph_(graph) {
  if (!generator_) throw std::invalid_argument("task planner: no triplet generator");
  if (options_.use_graph && !graph_) throw std::invalid_argument("task planner: use_graph is set but no graph given");
  if (options_.lookahead < 1) throw std::invalid_argument("task planner: lookahead must be at least 1");
}

void TaskPlanner::Reset(const std::string& instruction, const std::vector<std::string>& nouns) {
  awaiting_release_ = false;
  violated_checks_.clear();
  instruction_ = ParseInstruction(instruction, nouns);
  nouns_ = nouns;
  actionable_ = ActionableTriplets(instruction_, nouns_);
  generator_->Reset();
  started_ = false;
  node_ = -1;
  subgoal_.reset();
  guards_.clear();
  goal_perceived_ = false;
  last_scale_.clear();
  last_change_s_ = 0;
  replans_ = widenings_ = 0;
}

std::string TaskPlanner::current_node() const {
  if (!graph_ || node_ < 0) return "";
  return graph_->nodes()[node_].triplet.ToString();
}

std::vector<Triplet> TaskPlanner::Candidates() const {
  if (!options_.use_graph || node_ < 0) return actionable_;
  // The row, looked through over nodes the planner does not issue.
  std::set<Triplet> allowed;
  std::vector<int> frontier{node_};
  std::set<int> visited{node_};
  for (int depth = 0; depth < options_.lookahead && !frontier.empty(); ++depth) {
    std::vector<int> next;
    for (int n : frontier) {
      for (int s : graph_->Successors(n)) {
        const Triplet& t = graph_->nodes()[s].triplet;
        if (IsActionable(instruction_, t)) {
          allowed.insert(t);
        } else if (visited.insert(s).second) {
          next.push_back(s);
        }
      }
    }
    frontier = std::move(next);
  }
  std::set<std::string> graph_nouns;
  for (const auto& n : graph_->nodes()) {
    graph_nouns.insert(n.triplet.subject);
    graph_nouns.insert(n.triplet.object);
  }
  std::vector<Triplet> out;
  for (const Triplet& t : actionable_) {
    // The graph masks only what it has seen: a triplet of an unseen noun stays a candidate.
    const bool seen = graph_nouns.count(t.subject) && graph_nouns.count(t.object);
    if (allowed.count(t) || !seen) out.push_back(t);
  }
  return out;
}

void TaskPlanner::Relocalize(const RelationTable& table, const std::string& why, std::vector<std::string>* events) {
  if (!options_.use_graph) return;
  // The node consistent with the table: of the nodes whose triplet holds now, the goal relation
  // furthest along the goal; else the scale's state; else the one most paths start from (then
  // the most visited).
  int best = -1;
  long best_score = -1;
  for (size_t i = 0; i < graph_->nodes().size(); ++i) {
    const auto& n = graph_->nodes()[i];
    if (!table.Holds(n.triplet)) continue;
    long score = 0;
    const auto g = std::find(instruction_.goal.begin(), instruction_.goal.end(), n.triplet);
    if (g != instruction_.goal.end()) {
      score = 3000000 + 1000 * static_cast<long>(g - instruction_.goal.begin());
    } else if (n.triplet.subject == rel::kLeftPan && n.triplet.object == rel::kRightPan) {
      score = 2000000;
    } else {
      score = 1000 * static_cast<long>(n.starts) + n.visits;
    }
    if (score > best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  node_ = best;
  events->push_back("relocalize (" + why + "): " +
                    (node_ < 0 ? std::string("no graph node holds in the perceived table; every triplet is a candidate")
                               : "at " + graph_->nodes()[node_].triplet.ToString()));
}

void TaskPlanner::AddGuard(const Triplet& t, const RelationTable& table) {
  DropGuardOn(t.subject, t.object);
  const std::string now = table.Get(t.subject, t.object);
  guards_.push_back({t.subject, now.empty() ? t.relation : now, t.object});
}

void TaskPlanner::DropGuardOn(const std::string& subject, const std::string& object) {
  violated_checks_.erase({subject, object});
  guards_.erase(std::remove_if(guards_.begin(), guards_.end(),
                               [&](const Triplet& g) { return g.subject == subject && g.object == object; }),
                guards_.end());
}

std::vector<std::string> TaskPlanner::Update(const RelationTable& table, double t_s, bool hand_open) {
  std::vector<std::string> events;
  const bool balance = instruction_.form == TaskForm::kBalance;
  if (!started_) {
    started_ = true;
    last_change_s_ = t_s;
    Relocalize(table, "start", &events);
  }
  const std::string scale = table.Get(rel::kLeftPan, rel::kRightPan);
  if (balance && scale != last_scale_) {
    last_scale_ = scale;
    last_change_s_ = t_s;
  }

  // Guards: every check re-evaluates them.
  std::vector<Triplet> violated;
  for (const Triplet& g : guards_) {
    const std::string now = table.Get(g.subject, g.object);
    if (now.empty()) continue;
    int& checks = violated_checks_[{g.subject, g.object}];
    checks = now != g.relation ? checks + 1 : 0;
    if (checks >= options_.guard_confirm_checks) violated.push_back(g);
  }
  if (!violated.empty()) {
    for (const Triplet& g : violated) {
      events.push_back("guard violated: " + g.ToString() + " now (" + g.subject + ", " +
                       table.Get(g.subject, g.object) + ", " + g.object + ")");
      DropGuardOn(g.subject, g.object);
    }
    generator_->Forget();
    goal_perceived_ = false;
    if (subgoal_) events.push_back("subgoal " + subgoal_->ToString() + " dropped");
    subgoal_.reset();
    ++replans_;
    last_change_s_ = t_s;
    Relocalize(table, "guard violated", &events);
    events.push_back("replan");
  }

  const bool released = hand_open || !options_.placed_after_release;
  const auto placement = [](const Triplet& t) {
    return t.subject != rel::kGripper && (t.relation == rel::kOn || t.relation == rel::kIn);
  };
  const bool perceived = subgoal_ && table.Holds(*subgoal_);
  const bool waits = perceived && !released && placement(*subgoal_);
  if (waits && !awaiting_release_) events.push_back("subgoal " + subgoal_->ToString() + " perceived; waiting for the release");
  awaiting_release_ = waits;
  if (perceived && !waits) {
    events.push_back("subgoal reached: " + subgoal_->ToString());
    AddGuard(*subgoal_, table);
    const int n = graph_ && options_.use_graph ? graph_->FindNode(*subgoal_) : -1;
    if (n >= 0)
      node_ = n;
    else
      Relocalize(table, "reached subgoal " + subgoal_->ToString() + " is no graph node", &events);
    subgoal_.reset();
    last_change_s_ = t_s;
  }

  // A goal pair not perceived at this check keeps what was perceived before (as guards do).
  const bool goal_holds = released && std::all_of(instruction_.goal.begin(), instruction_.goal.end(), [&](const Triplet& g) {
    return table.Holds(g) || (goal_perceived_ && !table.Perceived(g.subject, g.object));
  });
  if (goal_holds) {
    if (!goal_perceived_) {
      events.push_back("goal holds (perceived)");
      for (const Triplet& g : instruction_.goal) AddGuard(g, table);
      if (subgoal_) events.push_back("subgoal " + subgoal_->ToString() + " dropped (goal holds)");
      subgoal_.reset();
    }
    goal_perceived_ = true;
    return events;
  }
  goal_perceived_ = false;
  if (subgoal_) return events;                                                    // still pursuing it
  if (balance && t_s - last_change_s_ < options_.settle_s - 1e-9) return events;  // let the scale settle

  GeneratorQuery q;
  q.instruction = instruction_;
  q.nouns = nouns_;
  q.table = table;
  q.candidates = Candidates();
  q.current_node = current_node();
  GeneratorAnswer a = generator_->Next(q);
  std::string source = options_.use_graph ? "of the row of " + (q.current_node.empty() ? "(none)" : q.current_node)
                                          : "(no graph: every triplet)";
  if (!a.next && options_.use_graph && q.candidates.size() < actionable_.size()) {
    events.push_back("graph row of " + (q.current_node.empty() ? std::string("(none)") : q.current_node) +
                     " offers no way forward (" + a.why + "): scoring every triplet");
    ++widenings_;
    q.candidates = actionable_;
    a = generator_->Next(q);
    source = "of every triplet";
  }
  if (!a.next) return events;
  subgoal_ = a.next;
  // The subgoal changes its pair's relation: that pair is no longer guarded.
  DropGuardOn(subgoal_->subject, subgoal_->object);
  events.push_back("subgoal -> " + subgoal_->ToString() + ": " + a.why + " (" + std::to_string(q.candidates.size()) +
                   " candidates " + source + ")");
  return events;
}

}  // namespace tts::planner
