#include "harness/learn/verifier_examples.h"

#include <stdexcept>

#include "harness/learn/ltp_examples.h"
#include "harness/learn/pan_mirror.h"

namespace tts::learn {

std::vector<relation::VerifierExample> ExtractVerifierExamples(const dataset::DatasetReader& reader,
                                                               const dataset::DemoInfo& demo, int stride,
                                                               const relation::VerifierFeatureConfig& features,
                                                               int demo_id, bool mirror_pans) {
  const auto labels = LabelMapOf(demo);
  const auto codes = GlobalCodes(reader.path(), demo);
  perception::PerceptionStandIn perception({}, demo.spec.seed);
  // The tokens are only read for geometry, kinds and feasibility: their crops can be tiny.
  relation::LtpFeatureConfig token_features;
  token_features.crop_px = 8;
  std::vector<relation::VerifierExample> out;
  dataset::Sample sample;
  // The frame's pair examples; `mirrored`: with the pans' nouns swapped (pan_mirror.h).
  const auto add = [&](const std::vector<robots::CameraFrame>& frames,
                       const std::vector<std::vector<perception::InstanceView>>& per_view, bool mirrored) {
    const auto tokens = relation::BuildLtpInput(frames, per_view, sample.gripper_width_m, token_features);
    for (size_t p = 0; p < demo.spec.relation_pairs.size(); ++p) {
      const int local = sample.relations.at(p);
      if (local < 0 || local >= static_cast<int>(codes.size())) continue;
      const auto& pair = demo.spec.relation_pairs[p];
      const LabelledPair l =
          mirrored ? MirrorPair(pair.subject, pair.object, codes[local]) : LabelledPair{pair.subject, pair.object, codes[local]};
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
  };
  for (int t = 0; t < demo.num_samples; t += stride) {
    reader.ReadSample(demo, t, &sample);
    const auto frames = CameraFramesOf(demo, sample);
    std::vector<std::vector<perception::InstanceView>> per_view;
    for (const auto& f : frames) per_view.push_back(perception.Perceive(f, labels));
    add(frames, per_view, false);
    if (mirror_pans && PerceivesPan(per_view)) {
      MirrorPanLabels(&per_view);
      add(frames, per_view, true);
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
        const bool mirror = data.mirror_pans && !validation;  // validation: the frames as they are
        for (auto& e : ExtractVerifierExamples(reader, demo, data.stride, features, demo_id, mirror))
          dst.push_back(std::move(e));
      });
  return d;
}

}  // namespace tts::learn
