#include "harness/rig/framing.h"

#include <algorithm>
#include <map>

#include "harness/rig/sim_rig.h"
#include "harness/sensors/mask_extents.h"
#include "scenarios/task.h"

namespace tts::rig {

std::vector<FramingRow> MeasureFraming(const scenarios::ScenarioSpec& spec, const FramingOptions& options) {
  struct Samples {
    int instances = 0, at_border = 0, min_margin = 1 << 30;
    std::vector<int> across, pixels;
  };
  std::vector<std::string> views, kinds;
  std::map<std::pair<std::string, std::string>, Samples> samples;
  for (int episode = 0; episode < options.episodes; ++episode) {
    scenarios::Task task(spec, spec.EpisodeSeed(episode));
    SimRig rig(task.scene(), options.width, options.height);
    task.Build(&rig.world());
    rig.cameras().SetSegmentation(true);
    rig.cameras().SetRobotHidden(options.hide_robot);
    while (rig.world().time_s() < options.settle_s) rig.world().Step();
    const std::vector<robots::CameraFrame>& frames = rig.cameras().Capture();
    const world::World& world = rig.world();
    for (const robots::CameraFrame& f : frames) {
      if (std::find(views.begin(), views.end(), f.name) == views.end()) views.push_back(f.name);
      const std::map<uint16_t, sensors::MaskExtent> extents = sensors::MaskExtents(f.segmentation);
      for (int o = 0; o < world.num_objects(); ++o) {
        if (world.ObjectRemoved(o)) continue;
        const scenarios::TaskObject& object = task.objects().at(o);
        const std::string kind = object.kind.empty() ? object.spec.name : object.kind;
        if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) kinds.push_back(kind);
        Samples& s = samples[{f.name, kind}];
        ++s.instances;
        const auto it = extents.find(world.ObjectEntityId(o));
        if (it == extents.end()) continue;
        s.across.push_back(it->second.across_px());
        s.pixels.push_back(it->second.pixels);
        s.at_border += it->second.at_border();
        s.min_margin = std::min(s.min_margin, it->second.margin_px);
      }
    }
  }
  std::vector<FramingRow> rows;
  for (const std::string& view : views)
    for (const std::string& kind : kinds) {
      auto it = samples.find({view, kind});
      if (it == samples.end()) continue;
      Samples& s = it->second;
      FramingRow row;
      row.view = view;
      row.kind = kind;
      row.instances = s.instances;
      row.visible = static_cast<int>(s.across.size());
      row.at_border = s.at_border;
      row.min_margin_px = s.across.empty() ? 0 : s.min_margin;
      if (!s.across.empty()) {
        std::sort(s.across.begin(), s.across.end());
        row.min_across_px = s.across.front();
        row.median_across_px = s.across[s.across.size() / 2];
        row.min_pixels = *std::min_element(s.pixels.begin(), s.pixels.end());
      }
      rows.push_back(row);
    }
  return rows;
}

}  // namespace tts::rig
