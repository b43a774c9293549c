#include "harness/episode/video_recorder.h"

#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace tts::episode {

struct VideoRecorder::Impl {
  cv::VideoWriter writer;
};

VideoRecorder::VideoRecorder(const std::string& path, double fps, int view_height_px)
    : impl_(std::make_unique<Impl>()), path_(path), fps_(fps), view_height_px_(view_height_px) {}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::Add(const std::vector<robots::CameraFrame>& views, const FrameOverlay& overlay) {
  constexpr int kBanner = 100;  // px of text above the views
  std::vector<cv::Mat> scaled;
  for (size_t k = 0; k < views.size(); ++k) {
    const robots::CameraFrame& v = views[k];
    const cv::Mat rgb(v.rgb.height, v.rgb.width, CV_8UC3, const_cast<uint8_t*>(v.rgb.data.data()));
    cv::Mat bgr, big;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    const double s = static_cast<double>(view_height_px_) / v.rgb.height;
    cv::resize(bgr, big, cv::Size(), s, s, s >= 2 ? cv::INTER_NEAREST : cv::INTER_AREA);
    // Predicted tracks: x's points cyan, y's magenta, a dot where each starts.
    for (const controllers::DrawnTrack& tr : overlay.tracks) {
      if (tr.view != static_cast<int>(k) || tr.uv.size() < 2) continue;
      const cv::Scalar colour = tr.role == 0 ? cv::Scalar(255, 255, 0) : cv::Scalar(255, 0, 255);
      std::vector<cv::Point> path;
      for (size_t i = 0; i + 1 < tr.uv.size(); i += 2)
        path.emplace_back(static_cast<int>(tr.uv[i] * s), static_cast<int>(tr.uv[i + 1] * s));
      cv::polylines(big, path, false, colour, 1, cv::LINE_AA);
      cv::circle(big, path.front(), 2, colour, cv::FILLED, cv::LINE_AA);
    }
    scaled.push_back(big);
  }
  cv::Mat row;
  cv::hconcat(scaled, row);
  cv::Mat frame(row.rows + kBanner, row.cols, CV_8UC3, cv::Scalar(30, 30, 30));
  row.copyTo(frame(cv::Rect(0, kBanner, row.cols, row.rows)));

  if (!overlay.perturbations.empty()) {
    recent_perturbations_ = overlay.perturbations;
    perturbation_shown_until_s_ = overlay.t_s + 2.0;  // keep it readable for 2 s
  }
  for (const std::string& e : overlay.events) {
    if (e.rfind("planner:", 0) == 0) {
      recent_event_ = e;
      event_shown_until_s_ = overlay.t_s + 3.0;  // keep it readable for 3 s
    } else {  // the relation monitor's flags and verifier calls, guards
      recent_relation_event_ = e;
      relation_event_shown_until_s_ = overlay.t_s + 3.0;
    }
  }
  char time_text[32];
  std::snprintf(time_text, sizeof time_text, "t = %6.2f s", overlay.t_s);
  const cv::Scalar white(235, 235, 235), orange(40, 150, 255);
  cv::putText(frame, time_text, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, white, 1, cv::LINE_AA);
  cv::putText(frame, "subgoal: " + (overlay.subgoal.empty() ? std::string("-") : overlay.subgoal), {160, 22},
              cv::FONT_HERSHEY_SIMPLEX, 0.6, white, 1, cv::LINE_AA);
  if (overlay.t_s <= perturbation_shown_until_s_)
    for (size_t i = 0; i < recent_perturbations_.size() && i < 1; ++i)
      cv::putText(frame, "PERTURBATION: " + recent_perturbations_[i], {10, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.55, orange,
                  1, cv::LINE_AA);

  if (overlay.t_s <= event_shown_until_s_) {
    const std::string text = recent_event_.size() > 110 ? recent_event_.substr(0, 107) + "..." : recent_event_;
    cv::putText(frame, text, {10, 70}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(80, 220, 255), 1, cv::LINE_AA);
  }
  if (overlay.t_s <= relation_event_shown_until_s_) {
    const std::string& e = recent_relation_event_;
    const std::string text = e.size() > 110 ? e.substr(0, 107) + "..." : e;
    cv::putText(frame, text, {10, 92}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(140, 255, 140), 1, cv::LINE_AA);
  }

  if (!impl_->writer.isOpened()) {
    impl_->writer.open(path_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, frame.size());
    if (!impl_->writer.isOpened()) throw std::runtime_error(path_ + ": cannot open the video for writing");
  }
  impl_->writer.write(frame);
  ++frames_;
}

}  // namespace tts::episode
