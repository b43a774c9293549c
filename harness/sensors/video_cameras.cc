#include "harness/sensors/video_cameras.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/config/yaml_config.h"
#include "robots/cameras/camera_rig_yaml.h"

namespace tts::sensors {
namespace {

bool IsIndex(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Centre crop of a w×h image to the aspect of out_w×out_h (the rig's output convention).
cv::Rect CentreCrop(int w, int h, int out_w, int out_h) {
  const double aspect = static_cast<double>(out_w) / out_h;
  if (static_cast<double>(w) / h > aspect) {
    const int cw = static_cast<int>(std::lround(h * aspect));
    return {(w - cw) / 2, 0, cw, h};
  }
  const int ch = static_cast<int>(std::lround(w / aspect));
  return {0, (h - ch) / 2, w, ch};
}

}  // namespace

VideoCameraRig LoadVideoCameraRig(const std::string& path) {
  const config::ConfigNode root = config::ConfigNode::LoadFile(path);
  if (!root.IsMap()) root.Fail("a map with 'cameras' and 'sources'");
  root.RequireOnlyKeys({"cameras", "sources"});
  VideoCameraRig out;
  out.rig = root.Has("cameras") ? robots::ReadCameraRig(root["cameras"], robots::DefaultCameraRig())
                                : robots::DefaultCameraRig();
  if (!root.Has("sources"))
    throw config::ConfigError(path + ": key 'sources' is missing (which device feeds which camera)");
  const config::ConfigNode sources = root["sources"];
  if (!sources.IsMap()) sources.Fail("a map from camera name to a device, GStreamer pipeline or video file");
  std::vector<std::string> names;
  for (const robots::CameraSpec& c : out.rig) {
    if (!sources.Has(c.name))
      throw config::ConfigError(path + ": sources: no source for camera '" + c.name +
                                "' (every camera of the rig needs one)");
    out.sources.push_back(sources[c.name].AsString());
    names.push_back(c.name);
  }
  sources.RequireOnlyKeys(names);
  return out;
}

struct VideoCameras::Impl {
  VideoCameraRig rig;
  MountPose base_T_mount;
  std::vector<cv::VideoCapture> captures;
  std::vector<bool> is_file;
  std::vector<robots::CameraFrame> frames;
  cv::Mat bgr, rgb, resized;
};

VideoCameras::VideoCameras(VideoCameraRig rig, MountPose base_T_mount) : impl_(std::make_unique<Impl>()) {
  impl_->rig = std::move(rig);
  impl_->base_T_mount = std::move(base_T_mount);
  if (impl_->rig.sources.size() != impl_->rig.rig.size())
    throw std::invalid_argument("video cameras: " + std::to_string(impl_->rig.rig.size()) + " cameras but " +
                                std::to_string(impl_->rig.sources.size()) + " sources");
  for (size_t i = 0; i < impl_->rig.rig.size(); ++i) {
    const std::string& source = impl_->rig.sources[i];
    cv::VideoCapture capture;
    bool file = false;
    if (IsIndex(source)) {
      capture.open(std::stoi(source), cv::CAP_V4L2);
    } else if (source.find('!') != std::string::npos) {
      capture.open(source, cv::CAP_GSTREAMER);
    } else if (source.rfind("/dev/video", 0) == 0) {
      capture.open(source, cv::CAP_V4L2);
    } else {
      capture.open(source);
      file = true;
    }
    if (!capture.isOpened())
      throw std::runtime_error("camera '" + impl_->rig.rig[i].name + "': cannot open '" + source + "'");
    impl_->captures.push_back(std::move(capture));
    impl_->is_file.push_back(file);
  }
  impl_->frames.resize(impl_->rig.rig.size());
}

VideoCameras::~VideoCameras() = default;

const std::vector<robots::CameraFrame>& VideoCameras::Capture() {
  Impl& m = *impl_;
  for (size_t i = 0; i < m.rig.rig.size(); ++i) {
    const robots::CameraSpec& c = m.rig.rig[i];
    cv::VideoCapture& capture = m.captures[i];
    if (!capture.read(m.bgr) && m.is_file[i]) {  // a file at its end starts again
      capture.set(cv::CAP_PROP_POS_FRAMES, 0);
      capture.read(m.bgr);
    }
    if (m.bgr.empty()) throw std::runtime_error("camera '" + c.name + "': no frame from '" + m.rig.sources[i] + "'");
    cv::cvtColor(m.bgr, m.rgb, m.bgr.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
    const cv::Mat crop = m.rgb(CentreCrop(m.rgb.cols, m.rgb.rows, c.width, c.height));
    cv::resize(crop, m.resized, cv::Size(c.width, c.height), 0, 0, cv::INTER_AREA);
    robots::CameraFrame& f = m.frames[i];
    f.name = c.name;
    f.K = c.K();
    if (f.rgb.width != c.width || f.rgb.height != c.height) f.rgb = robots::RgbImage(c.width, c.height);
    for (int v = 0; v < c.height; ++v)
      std::copy_n(m.resized.ptr<uint8_t>(v), static_cast<size_t>(c.width) * 3, &f.rgb.at(0, v));
    f.depth_m = robots::DepthImage();
    f.segmentation = robots::SegmentationImage();
    f.world_T_cam = c.mount == robots::kWorldMount ? c.mount_T_cam : m.base_T_mount(c.mount) * c.mount_T_cam;
  }
  return m.frames;
}

}  // namespace tts::sensors
