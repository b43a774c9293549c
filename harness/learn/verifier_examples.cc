#include "harness/learn/verifier_examples.h"

#include <stdexcept>

#include "harness/learn/ltp_examples.h"

namespace tts::learn {

std::vector<relation::VerifierExample> ExtractVerifierExamples(const dataset::DatasetReader& reader,
                                                               const dataset::DemoInfo& demo, int stride,
                                                               const relation::VerifierFeatureConfig& features,
                                                               int demo_id) {
  const auto labels = LabelMapOf(demo);
  const auto codes = GlobalCodes(reader.path(), demo);
  perception::PerceptionStandIn perception({}, demo.spec.seed);
  // The tokens are only read for geometry, kinds and feasibility: their crops can be tiny.
  relation::LtpFeatureConfig token_features;
  token_features.crop_px = 8;
  std::vector<relation::VerifierExample> out;
  dataset::Sample sample;
  for (int t = 0; t < demo.num_samples; t += stride) {
    reader.ReadSample(demo, t, &sample);
    const auto frames = CameraFramesOf(demo, sample);
    std::vector<std::vector<perception::InstanceView>> per_view;
    for (const auto& f : frames) per_view.push_back(perception.Perceive(f, labels));
    const auto tokens = relation::BuildLtpInput(frames, per_view, sample.gripper_width_m, token_features);
    for (size_t p = 0; p < demo.spec.relation_pairs.size(); ++p) {
      const int i = tokens.index_of(demo.spec.relation_pairs[p].subject);
      const int j = tokens.index_of(demo.spec.relation_pairs[p].object);
      const int local = sample.relations.at(p);
      if (i < 0 || j < 0 || local < 0 || local >= static_cast<int>(codes.size())) continue;
      relation::VerifierExample ex;
      ex.input = relation::BuildVerifierInput(tokens, i, j, frames, per_view, features);
      if (ex.input.num_feasible() == 0 || !ex.input.feasible.at(codes[local])) continue;
      ex.code = codes[local];
      ex.demo = demo_id;
      out.push_back(std::move(ex));
    }
  }
  return out;
}

VerifierTrainingData LoadVerifierTrainingData(const std::vector<std::string>& files,
                                              const relation::LtpDataConfig& data,
                                              const relation::VerifierFeatureConfig& features) {
  VerifierTrainingData d;
  d.summary = VisitAnnotatedDemos(
      files, data.validation_demos,
      [&](const dataset::DatasetReader& reader, const dataset::DemoInfo& demo, int demo_id, bool validation) {
        (validation ? d.val_demos : d.train_demos) += 1;
        auto& dst = validation ? d.val : d.train;
        for (auto& e : ExtractVerifierExamples(reader, demo, data.stride, features, demo_id))
          dst.push_back(std::move(e));
      });
  return d;
}

}  // namespace tts::learn
