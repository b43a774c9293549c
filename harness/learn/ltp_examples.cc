#include "harness/learn/ltp_examples.h"

#include <iostream>
#include <stdexcept>

#include "common/relations/vocabulary.h"

namespace tts::learn {

perception::LabelMap LabelMapOf(const dataset::DemoInfo& demo) {
  perception::LabelMap labels;
  for (const auto& inst : demo.spec.instances) labels[inst.seg_id] = inst.name;
  return labels;
}

std::vector<robots::CameraFrame> CameraFramesOf(const dataset::DemoInfo& demo, const dataset::Sample& s) {
  std::vector<robots::CameraFrame> frames(2);
  const dataset::ViewImages* views[2] = {&s.third_person, &s.eye_in_hand};
  const robots::Intrinsics* Ks[2] = {&demo.spec.third_person_K, &demo.spec.eye_in_hand_K};
  const char* names[2] = {"third_person", "eye_in_hand"};
  for (int k = 0; k < 2; ++k) {
    frames[k].name = names[k];
    frames[k].rgb = views[k]->rgb;
    frames[k].depth_m = views[k]->depth_m;
    frames[k].segmentation = views[k]->segmentation;
    frames[k].K = *Ks[k];
    frames[k].world_T_cam = views[k]->world_T_cam;
  }
  return frames;
}

std::vector<int> GlobalCodes(const std::string& file, const dataset::DemoInfo& demo) {
  std::vector<int> codes;
  for (const auto& name : demo.spec.relation_vocabulary) {
    try {
      codes.push_back(relations::Code(name));
    } catch (const std::exception&) {
      throw std::runtime_error(file + ": /data/" + demo.name + "/relations@vocabulary: relation '" + name +
                               "' is not in the vocabulary R (common/relations/vocabulary.h)");
    }
  }
  return codes;
}

void ForEachLabelledFrame(const dataset::DatasetReader& reader, const dataset::DemoInfo& demo, int stride,
                          bool mirror_pans, const LabelledFrameVisitor& visit) {
  const auto labels = LabelMapOf(demo);
  const auto codes = GlobalCodes(reader.path(), demo);
  perception::PerceptionStandIn perception({}, demo.spec.seed);
  dataset::Sample sample;
  std::vector<LabelledPair> pairs;
  for (int t = 0; t < demo.num_samples; t += stride) {
    reader.ReadSample(demo, t, &sample);
    const auto frames = CameraFramesOf(demo, sample);
    std::vector<std::vector<perception::InstanceView>> per_view;
    for (const auto& f : frames) per_view.push_back(perception.Perceive(f, labels));
    for (const bool mirrored : {false, true}) {
      if (mirrored) {
        if (!mirror_pans || !PerceivesPan(per_view)) break;
        MirrorPanLabels(&per_view);
      }
      pairs.clear();
      for (size_t p = 0; p < demo.spec.relation_pairs.size(); ++p) {
        const int local = sample.relations.at(p);
        if (local < 0 || local >= static_cast<int>(codes.size())) continue;
        const auto& pair = demo.spec.relation_pairs[p];
        pairs.push_back(mirrored ? MirrorPair(pair.subject, pair.object, codes[local])
                                 : LabelledPair{pair.subject, pair.object, codes[local]});
      }
      visit(frames, per_view, sample.gripper_width_m, pairs);
    }
  }
}

std::vector<relation::LtpExample> ExtractExamples(const dataset::DatasetReader& reader, const dataset::DemoInfo& demo,
                                                  int stride, const relation::LtpFeatureConfig& features, int demo_id,
                                                  bool mirror_pans) {
  std::vector<relation::LtpExample> out;
  ForEachLabelledFrame(reader, demo, stride, mirror_pans,
                       [&](const std::vector<robots::CameraFrame>& frames,
                           const std::vector<std::vector<perception::InstanceView>>& per_view, double gripper_width_m,
                           const std::vector<LabelledPair>& pairs) {
                         relation::LtpExample ex;
                         ex.input = relation::BuildLtpInput(frames, per_view, gripper_width_m, features);
                         ex.demo = demo_id;
                         for (const LabelledPair& l : pairs) {
                           const int i = ex.input.index_of(l.subject);
                           const int j = ex.input.index_of(l.object);
                           if (i >= 0 && j >= 0) ex.labels.push_back({i, j, l.code});
                         }
                         out.push_back(std::move(ex));
                       });
  return out;
}

std::vector<std::string> VisitAnnotatedDemos(
    const std::vector<std::string>& files, int validation_demos,
    const std::function<void(const dataset::DatasetReader&, const dataset::DemoInfo&, int demo_id, bool validation)>&
        visit) {
  std::vector<std::string> summary;
  int demo_id = 0;
  for (const auto& file : files) {
    dataset::DatasetReader reader(file);
    std::vector<const dataset::DemoInfo*> annotated;
    for (const auto& demo : reader.demos()) {
      if (demo.spec.annotated) annotated.push_back(&demo);
    }
    if (static_cast<int>(annotated.size()) < validation_demos + 1) {
      throw std::runtime_error(file + ": /data: " + std::to_string(annotated.size()) +
                               " demos with @annotated; training needs at least validation_demos + 1 = " +
                               std::to_string(validation_demos + 1));
    }
    const size_t n_train = annotated.size() - validation_demos;
    std::string line = file + ": train";
    for (size_t k = 0; k < annotated.size(); ++k) {
      if (k == n_train) line += "; validate";
      line += " " + annotated[k]->name;
      visit(reader, *annotated[k], demo_id++, k >= n_train);
    }
    summary.push_back(line);
  }
  return summary;
}

LtpTrainingData LoadTrainingData(const std::vector<std::string>& files, const relation::LtpDataConfig& data,
                                 const relation::LtpFeatureConfig& features) {
  LtpTrainingData d;
  d.summary = VisitAnnotatedDemos(
      files, data.validation_demos,
      [&](const dataset::DatasetReader& reader, const dataset::DemoInfo& demo, int demo_id, bool validation) {
        (validation ? d.val_demos : d.train_demos) += 1;
        auto& dst = validation ? d.val : d.train;
        const bool mirror = data.mirror_pans && !validation;  // validation: the frames as they are
        for (auto& e : ExtractExamples(reader, demo, data.stride, features, demo_id, mirror)) dst.push_back(std::move(e));
      });
  return d;
}

}  // namespace tts::learn
