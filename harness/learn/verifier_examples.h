#pragma once
// Verifier examples from a recorded dataset: the same frames and pairs as the LTP's examples
// (ltp_examples.h: the perception stand-in, the demo's recorded pairs with both instances
// perceived), each pair one example with its true relation. Only @annotated demos train.

#include <string>
#include <vector>

#include "controllers/tts/relation/verifier_model.h"
#include "harness/dataset/dataset_reader.h"

namespace tts::learn {

// Examples of every recorded, perceived pair in frames 0, stride, 2 stride, ... of `demo`;
// `mirror_pans`: also those of each frame that perceives a pan, mirrored (pan_mirror.h).
std::vector<relation::VerifierExample> ExtractVerifierExamples(const dataset::DatasetReader& reader,
                                                               const dataset::DemoInfo& demo, int stride,
                                                               const relation::VerifierFeatureConfig& features,
                                                               int demo_id, bool mirror_pans = false);

struct VerifierTrainingData {
  std::vector<relation::VerifierExample> train, val;
  int train_demos = 0, val_demos = 0;
  std::vector<std::string> summary;  // one line per file
};

// As LoadTrainingData (ltp_examples.h): the annotated demos of `files`, the last
// `validation_demos` of each file validating. Throws std::runtime_error naming the file if it has
// too few annotated demos.
VerifierTrainingData LoadVerifierTrainingData(const std::vector<std::string>& files,
                                              const relation::LtpDataConfig& data,
                                              const relation::VerifierFeatureConfig& features);

}  // namespace tts::learn
