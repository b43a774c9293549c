#pragma once
// LTP examples from a recorded dataset (docs/dataset.md): each chosen frame goes through the
// perception stand-in (the instance masks with their nouns) and the LTP's featurizer, and
// carries the true relations of the demo's recorded pairs whose two instances were perceived.
// Only demos with @annotated may give training labels; SelectDemos says which are which.

#include <functional>
#include <string>
#include <vector>

#include "controllers/tts/perception/perception_stand_in.h"
#include "controllers/tts/relation/ltp_model.h"
#include "harness/dataset/dataset_reader.h"
#include "harness/learn/pan_mirror.h"

namespace tts::learn {

// The stand-in's label map of a demo: each instance's segmentation id -> its name (the noun).
perception::LabelMap LabelMapOf(const dataset::DemoInfo& demo);

// A frame of a demo as the camera frames a controller would get (segmentation included).
std::vector<robots::CameraFrame> CameraFramesOf(const dataset::DemoInfo& demo, const dataset::Sample& sample);

// The demo's recorded pair codes mapped to the global vocabulary (a demo stores its own).
// Throws std::runtime_error naming the file and demo for a relation not in R.
std::vector<int> GlobalCodes(const std::string& file, const dataset::DemoInfo& demo);

// Frames 0, stride, 2 stride, ... of `demo` through the perception stand-in, each with the true
// relations of the demo's recorded pairs (codes of the global vocabulary; pairs whose relation
// is unrecorded left out). With `mirror_pans`, each frame that perceives a pan is visited a
// second time mirrored: its instances' and pairs' nouns swapped (pan_mirror.h).
using LabelledFrameVisitor =
    std::function<void(const std::vector<robots::CameraFrame>& frames,
                       const std::vector<std::vector<perception::InstanceView>>& per_view, double gripper_width_m,
                       const std::vector<LabelledPair>& pairs)>;
void ForEachLabelledFrame(const dataset::DatasetReader& reader, const dataset::DemoInfo& demo, int stride,
                          bool mirror_pans, const LabelledFrameVisitor& visit);

// Examples from frames 0, stride, 2 stride, ... of `demo`; `demo_id` tags them for the split.
// `mirror_pans`: each frame that perceives a pan gives a second example, mirrored (pan_mirror.h).
std::vector<relation::LtpExample> ExtractExamples(const dataset::DatasetReader& reader, const dataset::DemoInfo& demo,
                                                  int stride, const relation::LtpFeatureConfig& features, int demo_id,
                                                  bool mirror_pans = false);

// The split every relation model trains on: the annotated demos of each file, by demo — the
// last `validation_demos` of each file validate, the others train. Calls `visit` for each in
// file order with a running demo id and returns one line per file ("FILE: train demo_0 ...;
// validate demo_4"). Throws std::runtime_error naming the file if it has fewer annotated demos
// than validation_demos + 1.
std::vector<std::string> VisitAnnotatedDemos(
    const std::vector<std::string>& files, int validation_demos,
    const std::function<void(const dataset::DatasetReader&, const dataset::DemoInfo&, int demo_id, bool validation)>&
        visit);

struct LtpTrainingData {
  std::vector<relation::LtpExample> train, val;
  int train_demos = 0, val_demos = 0;
  std::vector<std::string> summary;  // one line per file: demos used for train / val
};

// Training and validation examples of the annotated demos of `files` (split by demo: the last
// `validation_demos` annotated demos of each file validate; data.mirror_pans mirrors training
// frames only). Throws std::runtime_error naming
// the file if it has fewer annotated demos than validation_demos + 1.
LtpTrainingData LoadTrainingData(const std::vector<std::string>& files, const relation::LtpDataConfig& data,
                                 const relation::LtpFeatureConfig& features);

}  // namespace tts::learn
