#include "harness/inspect/demo_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "harness/inspect/dataset_input.h"

namespace tts::inspect {
namespace {

constexpr int kLineHeight = 20;  // px per banner text line
constexpr int kBannerLines = 5;
constexpr int kBanner = kBannerLines * kLineHeight + 8;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;
const cv::Scalar kWhite(235, 235, 235), kGrey(160, 160, 160);
// BGR. Subject x: cyan; object y: magenta (Fig. 5 colours each instance's tracks apart).
const cv::Scalar kSubjectColour(255, 255, 0), kObjectColour(255, 0, 255);
constexpr int kShift = 4;  // fixed-point bits for sub-pixel drawing
constexpr double kOne = 1 << kShift;

bool Hidden(const std::string& relation) { return relation == "apart" || relation == "not_grasped"; }

int TextWidth(const std::string& s) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, kFontScale, 1, &baseline).width;
}

// Draws `s` at x on banner line `line` (0-based) and returns the x after it.
int Text(cv::Mat& frame, const std::string& s, int x, int line, const cv::Scalar& colour) {
  cv::putText(frame, s, {x, 4 + (line + 1) * kLineHeight - 6}, kFont, kFontScale, colour, 1, cv::LINE_AA);
  return x + TextWidth(s);
}

const dataset::SegmentTracks* TracksOf(const std::vector<dataset::SegmentTracks>& tracks, int transition) {
  for (const dataset::SegmentTracks& st : tracks)
    if (st.transition == transition) return &st;
  return nullptr;
}

// A track point in canvas coordinates (fixed point): uv has pixel centres at +0.5, OpenCV's
// drawing at integers.
bool CanvasPoint(float u, float v, int x0, int y0, int scale, cv::Point* out) {
  if (!std::isfinite(u) || !std::isfinite(v) || std::abs(u) > 1e5f || std::abs(v) > 1e5f) return false;
  *out = cv::Point(static_cast<int>(std::lround((x0 + u * scale - 0.5) * kOne)),
                   static_cast<int>(std::lround((y0 + v * scale - 0.5) * kOne)));
  return true;
}

void DrawTracks(cv::Mat& frame, const dataset::ViewTracks& vt, int f, int x0, int y0, const VideoOptions& o) {
  if (f < 0 || f >= vt.frames) return;
  const int Q = vt.points;
  const size_t n = static_cast<size_t>(vt.frames) * Q;
  if (Q < 0 || vt.instance.size() != static_cast<size_t>(Q) || vt.gt_uv.size() != 2 * n || vt.lk_uv.size() != 2 * n ||
      vt.gt_visible.size() != n || vt.lk_tracked.size() != n)
    throw std::invalid_argument("tracks: arrays do not match " + std::to_string(vt.frames) + " frames x " +
                                std::to_string(Q) + " points");
  auto at = [Q](int frame_index, int p) { return static_cast<size_t>(frame_index) * Q + p; };
  const int radius = std::max(2, o.scale);
  for (int p = 0; p < Q; ++p) {
    const cv::Scalar& colour = vt.instance[p] == 0 ? kSubjectColour : kObjectColour;
    // Tracker trail: back from f while the point was tracked.
    if (vt.lk_tracked[at(f, p)]) {
      std::vector<cv::Point> trail;
      for (int j = f; j >= 0 && j > f - o.trail_frames && vt.lk_tracked[at(j, p)]; --j) {
        cv::Point q;
        if (!CanvasPoint(vt.lk_uv[2 * at(j, p)], vt.lk_uv[2 * at(j, p) + 1], x0, y0, o.scale, &q)) break;
        trail.push_back(q);
      }
      if (trail.size() > 1) cv::polylines(frame, trail, false, colour, 1, cv::LINE_AA, kShift);
      if (!trail.empty())
        cv::circle(frame, trail.front(), static_cast<int>(1.0 * kOne), colour, cv::FILLED, cv::LINE_AA, kShift);
    }
    // Ground truth: a hollow circle where the point really is, if visible.
    cv::Point g;
    if (vt.gt_visible[at(f, p)] && CanvasPoint(vt.gt_uv[2 * at(f, p)], vt.gt_uv[2 * at(f, p) + 1], x0, y0, o.scale, &g))
      cv::circle(frame, g, static_cast<int>(radius * kOne), colour, 1, cv::LINE_AA, kShift);
  }
}

cv::Mat ViewMat(const robots::RgbImage& rgb, int scale) {
  if (rgb.width <= 0 || rgb.height <= 0 || rgb.data.size() != static_cast<size_t>(rgb.width) * rgb.height * 3)
    throw std::invalid_argument("ComposeDemoFrame: empty or malformed view image");
  const cv::Mat in(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data()));
  cv::Mat bgr, big;
  cv::cvtColor(in, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  return big;
}

cv::Mat ComposeBgr(const dataset::DemoInfo& demo, const std::vector<dataset::SegmentTracks>& tracks,
                   const dataset::Sample& sample, int t, double frame_period_s, const VideoOptions& o) {
  const cv::Mat tp = ViewMat(sample.third_person.rgb, o.scale), eih = ViewMat(sample.eye_in_hand.rgb, o.scale);
  const int views_h = std::max(tp.rows, eih.rows);
  const int width = (tp.cols + eih.cols + 1) / 2 * 2, height = (kBanner + views_h + 1) / 2 * 2;  // even, for MPEG-4
  cv::Mat frame(height, width, CV_8UC3, cv::Scalar(30, 30, 30));
  tp.copyTo(frame(cv::Rect(0, kBanner, tp.cols, tp.rows)));
  eih.copyTo(frame(cv::Rect(tp.cols, kBanner, eih.cols, eih.rows)));

  // Line 0: time and the demo.
  char head[128];
  if (frame_period_s > 0)
    std::snprintf(head, sizeof head, "t = %6.2f s  (frame %d/%d)", t * frame_period_s, t, demo.num_samples);
  else
    std::snprintf(head, sizeof head, "frame %d/%d", t, demo.num_samples);
  const std::string who = demo.spec.scenario + "   seed " + std::to_string(demo.spec.seed) + "   " +
                          dataset::ToString(demo.spec.embodiment) + "   " + demo.name +
                          (demo.spec.annotated ? " (annotated)" : "");
  Text(frame, who, Text(frame, head, 10, 0, kWhite) + 20, 0, kWhite);

  // Line 1: the transition of this segment; line 2: whose tracks are which colour.
  const int m = CurrentTransition(demo, t);
  const dataset::SegmentTracks* st = m >= 0 ? TracksOf(tracks, m) : nullptr;
  if (m < 0) {
    Text(frame, "transition: - (after the last change)", 10, 1, kGrey);
    Text(frame, "tracks: -", 10, 2, kGrey);
  } else {
    const dataset::Transition& tr = demo.transitions[m];
    Text(frame,
         "transition " + std::to_string(m + 1) + "/" + std::to_string(demo.transitions.size()) + ": " +
             TransitionText(tr),
         10, 1, kWhite);
    if (st == nullptr) {
      Text(frame, "tracks: none stored for this segment", 10, 2, kGrey);
    } else {
      int x = Text(frame, "tracks:", 10, 2, kWhite) + 8;
      x = Text(frame, "x = " + tr.subject, x, 2, kSubjectColour) + 12;
      x = Text(frame, "y = " + tr.object, x, 2, kObjectColour) + 12;
      Text(frame, "(trails: LK, last " + std::to_string(o.trail_frames) + " frames; circles: ground truth)", x, 2,
           kGrey);
    }
  }

  // Lines 3-4: the table's non-trivial relations, wrapped.
  std::vector<std::string> words;
  for (const relations::Triplet& c : CurrentRelations(demo, sample)) words.push_back(c.ToString());
  std::string line = "relations:";
  int row = 3;
  if (words.empty()) line += " -";
  for (size_t i = 0; i < words.size() && row < kBannerLines; ++i) {
    const std::string next = line + "  " + words[i];
    if (TextWidth(next) + 20 > width && line.size() > 12) {
      const bool last_row = row == kBannerLines - 1;
      Text(frame, last_row ? line + "  ..." : line, 10, row, kWhite);
      ++row;
      line = "          " + words[i];
    } else {
      line = next;
    }
  }
  if (row < kBannerLines) Text(frame, line, 10, row, kWhite);

  if (st != nullptr) {
    const int f = t - demo.transitions[m].frame_start;
    DrawTracks(frame, st->third_person, f, 0, kBanner, o);
    DrawTracks(frame, st->eye_in_hand, f, tp.cols, kBanner, o);
  }
  return frame;
}

void CheckOptions(const VideoOptions& o) {
  if (o.scale < 1 || o.scale > 16) throw std::invalid_argument("scale: expected 1..16, got " + std::to_string(o.scale));
  if (o.trail_frames < 1)
    throw std::invalid_argument("trail: expected >= 1 frames, got " + std::to_string(o.trail_frames));
  if (o.frames_every < 1)
    throw std::invalid_argument("frames every: expected >= 1, got " + std::to_string(o.frames_every));
}

}  // namespace

int CurrentTransition(const dataset::DemoInfo& demo, int t) {
  int best = -1;
  for (size_t i = 0; i < demo.transitions.size(); ++i) {
    const dataset::Transition& tr = demo.transitions[i];
    if (tr.frame_start <= t && t <= tr.frame_end && (best < 0 || tr.frame_start < demo.transitions[best].frame_start))
      best = static_cast<int>(i);
  }
  return best;
}

std::vector<relations::Triplet> CurrentRelations(const dataset::DemoInfo& demo, const dataset::Sample& sample) {
  const dataset::DemoSpec& s = demo.spec;
  std::vector<relations::Triplet> out;
  for (size_t p = 0; p < sample.relations.size() && p < s.relation_pairs.size(); ++p) {
    const int code = sample.relations[p];
    if (code < 0 || static_cast<size_t>(code) >= s.relation_vocabulary.size())
      throw std::out_of_range("/data/" + demo.name + "/relations: code " + std::to_string(code) +
                              " outside the vocabulary of " + std::to_string(s.relation_vocabulary.size()));
    const std::string& r = s.relation_vocabulary[code];
    if (!Hidden(r)) out.push_back({s.relation_pairs[p].subject, r, s.relation_pairs[p].object});
  }
  return out;
}

std::string TransitionText(const dataset::Transition& t) {
  return t.subject + ": " + t.relation_from + " -> " + t.relation_to + " " + t.object;
}

robots::RgbImage ComposeDemoFrame(const dataset::DemoInfo& demo, const std::vector<dataset::SegmentTracks>& tracks,
                                  const dataset::Sample& sample, int t, double frame_period_s,
                                  const VideoOptions& options) {
  CheckOptions(options);
  const cv::Mat bgr = ComposeBgr(demo, tracks, sample, t, frame_period_s, options);
  robots::RgbImage out(bgr.cols, bgr.rows);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, out.data.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return out;
}

VideoSummary WriteDemoVideo(const std::string& dataset_path, const std::string& which, const std::string& out_path,
                            const VideoOptions& options) {
  CheckOptions(options);
  const dataset::DatasetReader reader = OpenDataset(dataset_path);
  const dataset::DemoInfo& demo = FindDemo(reader, which);
  if (demo.num_samples <= 0) throw DatasetInputError(dataset_path + ": /data/" + demo.name + ": has no frames");
  const std::optional<int> every = RecordEvery(reader.env_args_json());
  VideoSummary summary;
  summary.demo = demo.name;
  summary.fps_known = every.has_value();
  summary.fps = kControlRateHz / every.value_or(1);
  const double period_s = every ? *every / kControlRateHz : 0.0;
  const std::vector<dataset::SegmentTracks> tracks =
      GuardRead(dataset_path, "/data/" + demo.name + "/tracks", [&] { return reader.ReadTracks(demo); });

  if (!options.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.frames_dir, ec);
    if (ec) throw std::runtime_error(options.frames_dir + ": cannot create directory: " + ec.message());
  }
  cv::VideoWriter writer;
  try {
    dataset::Sample sample;
    for (int t = 0; t < demo.num_samples; ++t) {
      GuardRead(dataset_path, "/data/" + demo.name, [&] { reader.ReadSample(demo, t, &sample); });
      const cv::Mat frame = GuardRead(dataset_path, "/data/" + demo.name + " frame " + std::to_string(t),
                                      [&] { return ComposeBgr(demo, tracks, sample, t, period_s, options); });
      if (!writer.isOpened()) {
        writer.open(out_path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), summary.fps, frame.size());
        if (!writer.isOpened()) throw std::runtime_error(out_path + ": cannot open the video for writing");
        summary.width = frame.cols;
        summary.height = frame.rows;
      }
      writer.write(frame);
      ++summary.frames;
      if (!options.frames_dir.empty() && t % options.frames_every == 0) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05d.png", t);
        const std::string png = options.frames_dir + name;
        bool ok = false;
        try {
          ok = cv::imwrite(png, frame);
        } catch (const cv::Exception&) {
          ok = false;
        }
        if (!ok) throw std::runtime_error(png + ": cannot write PNG");
        ++summary.pngs;
      }
    }
  } catch (...) {
    if (writer.isOpened()) {
      writer.release();
      std::error_code ec;
      std::filesystem::remove(out_path, ec);
    }
    throw;
  }
  writer.release();
  return summary;
}

}  // namespace tts::inspect
