#pragma once
// How large a scenario's objects appear in its cameras: over the first episodes of a scenario,
// the smallest and median extent (harness/sensors/mask_extents.h: the smaller side of the
// mask's bounding box) of every kind of object in every view, at the episode's start. The
// numbers of docs/cameras.md; `tts render --scenario S --measure N` prints them.

#include <string>
#include <vector>

#include "scenarios/scenario_spec.h"

namespace tts::rig {

struct FramingRow {
  std::string view;  // camera name
  std::string kind;  // object template (or fixture) name, e.g. "frog", "blue_box"
  int instances = 0;
  int visible = 0;        // instances with at least one pixel
  int at_border = 0;      // visible instances touching the image's edge (possibly cut off)
  int min_margin_px = 0;  // the closest any visible instance comes to the image's edge
  int min_across_px = 0;  // over the visible instances
  int median_across_px = 0;
  int min_pixels = 0;
};

struct FramingOptions {
  int episodes = 10;  // the scenario's first episodes (their seeds)
  int width = 0;      // 0: the scenario's camera size
  int height = 0;
  double settle_s = 0.5;   // let objects come to rest first
  bool hide_robot = true;  // measure the scene's framing, not where the arm happens to be
};

// Rows by view (rig order), then kind (first appearance).
std::vector<FramingRow> MeasureFraming(const scenarios::ScenarioSpec& spec, const FramingOptions& options);

}  // namespace tts::rig
