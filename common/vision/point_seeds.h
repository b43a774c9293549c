#pragma once
// Where the points of a segment's tracks start: spread evenly inside the masks of the
// transition's two instances x and y at the segment's first frame. Deterministic (no RNG), so
// the same masks give the same seeds on every run and machine.

#include <cstdint>
#include <vector>

#include "robots/camera_frame.h"

namespace tts::vision {

// An instance mask: nonzero = the pixel belongs to the instance. Row-major, row 0 at the top.
using Mask = robots::Image<uint8_t, 1>;

struct SeedPoint {
  float u = 0;  // px, pixel centres at i + 0.5 (common/vision/camera_model.h)
  float v = 0;
  int instance = 0;  // 0 = x, 1 = y
};

// Up to per_instance seeds inside each mask, x's first then y's, each in raster order; every
// seed is a pixel centre. How they are chosen:
//  - margin: a pixel's distance to the mask border is d = the chessboard distance to the
//    nearest pixel outside the mask (outside the image counts as outside). Seeds keep
//    d > preferred_margin_px when the mask has at least per_instance such pixels, else the
//    margin is relaxed one pixel at a time down to 0 (any mask pixel). Border pixels are the
//    worst to track: their neighbourhood mixes the object with the background, and their
//    depth may belong to either.
//  - spread: a regular grid, centred on the bounding box of the kept pixels, with the largest
//    step that still hits at least per_instance of them; the hits are then thinned to exactly
//    per_instance by taking evenly spaced ones in raster order.
// A mask with fewer kept pixels than per_instance gives all of them; an empty mask none.
// Throws std::invalid_argument if per_instance or preferred_margin_px is negative or a mask's
// data does not match its size.
std::vector<SeedPoint> SeedPoints(const Mask& mask_x, const Mask& mask_y, int per_instance,
                                  int preferred_margin_px = 2);

}  // namespace tts::vision
