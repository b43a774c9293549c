#pragma once
// The verifier as the relation monitor uses it (cascade and only_verifier modes): given one
// ordered pair's input (verifier_input.h), the relation it sees, always one of the pair's
// feasible relations, or no answer. Backends: the learned verifier (verifier_model.h, the
// stand-in for the paper's LoRA-tuned InternVL2.5) and an OpenAI-compatible vision endpoint
// (endpoint_verifier.h). A call's latency is modelled in sim time (modelled_call_s: the robot
// holds while the verifier "thinks"); its real compute is measured by the caller.

#include <string>
#include <vector>

#include "controllers/tts/relation/verifier_input.h"

namespace tts::relation {

struct VerifierAnswer {
  int code = -1;     // the relation code; -1: no valid answer (a cascade treats it as "not confirmed")
  std::string note;  // why there is no answer (malformed reply, timeout...), for the trace
};

class RelationVerifier {
 public:
  virtual ~RelationVerifier() = default;
  virtual std::string name() const = 0;  // "learned", "endpoint"
  virtual const VerifierFeatureConfig& features() const = 0;
  virtual double modelled_call_s() const = 0;
  // One answer per pair, in order; each pair is one call (modelled_call_s each). Never throws
  // for a bad reply of a backend: that is an answer with code -1.
  virtual std::vector<VerifierAnswer> Verify(const std::vector<VerifierInput>& pairs) = 0;
};

}  // namespace tts::relation
