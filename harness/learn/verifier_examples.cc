#include "harness/learn/verifier_examples.h"

#include <stdexcept>

#include "harness/learn/ltp_examples.h"

namespace tts::learn {

std::vector<relation::VerifierExample> ExtractVerifierExamples(const dataset::DatasetReader& reader,
                                                               const dataset::DemoInfo& demo, int stride,
                                                               const relation::VerifierFeatureConfig& features,
                                                               int demo_id, bool mirror_pans) {
  // The tokens are only read for geometry, kinds and feasibility: their crops can be tiny.
  relation::LtpFeatureConfig token_features;
  token_features.crop_px = 8;
  std::vector<relation::VerifierExample> out;
  ForEachLabelledFrame(
      reader, demo, stride, mirror_pans,
      [&](const std::vector<robots::CameraFrame>& frames,
          const std::vector<std::vector<perception::InstanceView>>& per_view, double gripper_width_m,
          const std::vector<LabelledPair>& pairs) {
        const auto tokens = relation::BuildLtpInput(frames, per_view, gripper_width_m, token_features);
        for (const LabelledPair& l : pairs) {
          const int i = tokens.index_of(l.subject);
          const int j = tokens.index_of(l.object);
          if (i < 0 || j < 0) continue;
          relation::VerifierExample ex;
          ex.input = relation::BuildVerifierInput(tokens, i, j, frames, per_view, features);
          if (ex.input.num_feasible() == 0 || !ex.input.feasible.at(l.code)) continue;
          ex.code = l.code;
          ex.demo = demo_id;
          out.push_back(std::move(ex));
        }
      });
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
        const bool mirror = data.mirror_pans && !validation;  // validation: the frames as they are
        for (auto& e : ExtractVerifierExamples(reader, demo, data.stride, features, demo_id, mirror))
          dst.push_back(std::move(e));
      });
  return d;
}

}  // namespace tts::learn
