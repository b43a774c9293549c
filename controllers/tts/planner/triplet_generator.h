#pragma once
// Item 6: the next-triplet generator behind one interface. Given the parsed goal, the current
// perceived relation table and the candidates the temporal graph allows (the current node's
// row), it picks the next subgoal triplet, or none when nothing should be done now. Backends:
// the embedded one here (6a, standing in for GPT-4o; deterministic, reading only what it is
// given); an OpenAI-compatible chat endpoint (6b) is to come behind the same interface.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/tts/planner/instruction_grammar.h"
#include "controllers/tts/planner/relation_table.h"

namespace tts::planner {

struct GeneratorQuery {
  ParsedInstruction instruction;
  std::vector<std::string> nouns;   // the scene's perceived nouns
  RelationTable table;              // the current perceived relations
  std::vector<Triplet> candidates;  // what may be issued next (already masked by the graph)
  std::string current_node;         // the graph node the planner is at, for prompts and logs
};

struct GeneratorAnswer {
  std::optional<Triplet> next;  // none: nothing among the candidates makes progress now
  std::string why;              // for the trace
};

class TripletGenerator {
 public:
  virtual ~TripletGenerator() = default;
  virtual std::string name() const = 0;
  virtual void Reset() = 0;  // a new episode
  // Something changed that no subgoal did (a guard was violated): what was learnt from the
  // scene's responses may no longer hold.
  virtual void Forget() = 0;
  virtual GeneratorAnswer Next(const GeneratorQuery& query) = 0;
};

// The embedded backend. Stacking and placing: the first goal relation (instruction order) among
// the candidates that does not hold yet and can be made now (its support block in place, the
// moved block free). Balancing, from the perceived scale state (left_pan, lower | level |
// higher, right_pan) with the weights' pan relations: lower -> add a weight (w, in, right_pan),
// higher -> take one out (w, apart, right_pan), level -> nothing. Masses are not perceived, so
// it remembers the state seen with each set of weights in the pan (every subset of a set seen
// `lower` is lower too, every superset of one seen `higher` higher) and prefers moves to sets
// not known to miss; names break ties. Forget() clears what it saw (the frogs changed).
std::unique_ptr<TripletGenerator> MakeEmbeddedGenerator();

// The triplets a planner may issue for a parsed goal over the scene's nouns: stacking
// (x, on, y) for blocks x != y; placing (x, in, B) for objects x and the goal's containers B;
// balancing (w, in, right_pan) and (w, apart, right_pan) for the weights (the nouns other than
// the gripper and the pans).
std::vector<Triplet> ActionableTriplets(const ParsedInstruction& instruction, const std::vector<std::string>& nouns);
// Whether a triplet is of a kind the planner issues (relation on / in, or a weight's apart
// from right_pan in balancing).
bool IsActionable(const ParsedInstruction& instruction, const Triplet& t);

}  // namespace tts::planner
