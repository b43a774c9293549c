#pragma once
// Item 3d: the verifier interface (verifier.h) over an OpenAI-compatible vision chat endpoint
// (endpoint/chat_client.h). Per pair, one request: a prompt naming the pair and its feasible
// relation names as the only allowed answers, and per view the masked crop and a mask overlay
// (x red, y blue) as base64 PNGs; the answer is constrained where the server can (OpenAI's
// response_format json_schema with an enum; vLLM's guided_choice when asked) and always parsed
// strictly here: the reply must be exactly one allowed name, or {"relation": "<name>"}.
// A malformed or out-of-set reply, a timeout or an HTTP error is logged (stderr, key masked)
// and answered as "no answer" (code -1: the cascade keeps the old relation), never thrown.

#include <memory>
#include <string>

#include "controllers/tts/endpoint/chat_client.h"
#include "controllers/tts/relation/verifier.h"

namespace tts::relation {

struct EndpointVerifierConfig {
  std::string yaml;
  endpoint::ChatClientConfig endpoint;
  bool guided_choice = false;  // also send vLLM's guided_choice (other servers may refuse the key)
  VerifierFeatureConfig features{128, 0.2};
  double modelled_call_s = 0;  // 0: the measured wall time of the call is what the trace shows
};

// Keys: model (endpoint_verifier), endpoint {base_url, model, api_key_env, timeout_s, retries,
// max_tokens, guided_choice}, features {crop_px, margin}, modelled_call_s. Throws
// config::ConfigError naming the source and key. The key itself is never in the config.
EndpointVerifierConfig EndpointVerifierConfigFromYaml(const std::string& text, const std::string& source);

// The relation name `reply` strictly names among `allowed`, or "" (the parse rule above).
std::string ParseRelationReply(const std::string& reply, const std::vector<std::string>& allowed);

std::unique_ptr<RelationVerifier> MakeEndpointVerifier(const EndpointVerifierConfig& config);

}  // namespace tts::relation
