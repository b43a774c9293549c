#include "harness/learn/track_video.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "harness/inspect/dataset_input.h"
#include "harness/inspect/demo_video.h"
#include "harness/learn/track_evaluation.h"
#include "harness/learn/track_examples.h"

namespace tts::learn {

namespace {

constexpr int kScale = 3, kBanner = 44, kShift = 4, kOne = 1 << kShift;
const cv::Scalar kX(255, 255, 0), kY(255, 0, 255), kWhite(235, 235, 235);

cv::Mat ViewMat(const std::vector<uint8_t>& rgb, int px) {
  const cv::Mat in(px, px, CV_8UC3, const_cast<uint8_t*>(rgb.data()));
  cv::Mat bgr, big;
  cv::cvtColor(in, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, big, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
  return big;
}

cv::Point At(float u, float v) {
  return {static_cast<int>(std::lround(u * kScale * kOne)), static_cast<int>(std::lround(v * kScale * kOne))};
}

// Tracks of one view on `panel`: uv (Q*H*2) and which steps to draw (Q*H).
void Draw(cv::Mat& panel, const track::TrackViewInput& in, const std::vector<float>& uv,
          const std::vector<uint8_t>& draw, int H) {
  for (int q = 0; q < in.points(); ++q) {
    if (!in.present[q]) continue;
    const cv::Scalar& c = in.role[q] == 0 ? kX : kY;
    std::vector<cv::Point> line{At(in.uv[2 * q], in.uv[2 * q + 1])};
    for (int k = 0; k < H; ++k) {
      const size_t d = static_cast<size_t>(q) * H + k;
      if (!draw[d]) break;
      line.push_back(At(uv[2 * d], uv[2 * d + 1]));
    }
    if (line.size() > 1) cv::polylines(panel, line, false, c, 1, cv::LINE_AA, kShift);
    cv::circle(panel, line.front(), 2 * kOne, c, cv::FILLED, cv::LINE_AA, kShift);
  }
}

}  // namespace

TrackVideoSummary WriteTrackVideo(track::TrackPredictor& model, const std::string& dataset_path,
                                  const std::string& which, const std::string& out_path,
                                  const std::string& frames_dir) {
  const dataset::DatasetReader reader = inspect::OpenDataset(dataset_path);
  const dataset::DemoInfo& demo = inspect::FindDemo(reader, which);
  track::TrackConfig cfg = model.config();
  cfg.data.stride = 1;
  cfg.data.source = "gt";
  const auto examples = ExtractTrackExamples(reader, demo, cfg, 0);
  if (examples.empty()) throw std::runtime_error(dataset_path + ": " + demo.name + " has no tracked segments");
  const int px = cfg.network.image_px, H = cfg.network.horizon, side = px * kScale;
  const int width = 2 * side, height = kBanner + 2 * side;
  cv::VideoWriter writer(out_path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 15.0, cv::Size(width, height));
  if (!writer.isOpened()) throw std::runtime_error(out_path + ": cannot open the video for writing");
  if (!frames_dir.empty()) std::filesystem::create_directories(frames_dir);
  TrackVideoSummary s;
  s.width = width;
  s.height = height;
  TrackScore score;
  for (const auto& ex : examples) {
    const auto pred = model.Predict(ex.input);
    cv::Mat frame(height, width, CV_8UC3, cv::Scalar(30, 30, 30));
    const auto& tr = demo.transitions.at(ex.transition);
    char line[256];
    std::snprintf(line, sizeof line, "%s %s (%s) frame %d", demo.spec.scenario.c_str(), demo.name.c_str(),
                  dataset::ToString(demo.spec.embodiment).c_str(), ex.frame);
    cv::putText(frame, line, {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kWhite, 1, cv::LINE_AA);
    const std::string triplet = inspect::TransitionText(tr) + "    left: predicted, right: ground truth";
    cv::putText(frame, triplet, {6, 36}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kWhite, 1, cv::LINE_AA);
    for (int v = 0; v < track::kNumViews; ++v) {
      const auto& in = ex.input.views[v];
      cv::Mat left = ViewMat(in.rgb, px), right = left.clone();
      std::vector<uint8_t> all(static_cast<size_t>(in.points()) * H, 1);
      Draw(left, in, pred.views[v].uv, all, H);
      std::vector<uint8_t> seen(all.size());
      for (size_t d = 0; d < seen.size(); ++d) seen[d] = ex.targets[v].valid[d] && ex.targets[v].visible[d];
      Draw(right, in, ex.targets[v].uv, seen, H);
      left.copyTo(frame(cv::Rect(0, kBanner + v * side, side, side)));
      right.copyTo(frame(cv::Rect(side, kBanner + v * side, side, side)));
      ScoreView(ex, pred, v, &score);
    }
    writer.write(frame);
    if (!frames_dir.empty() && s.frames % 10 == 0) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%04d.png", ex.frame);
      cv::imwrite((std::filesystem::path(frames_dir) / name).string(), frame);
    }
    ++s.frames;
  }
  s.mean_ade_px = score.ade();
  return s;
}

}  // namespace tts::learn
