#pragma once
// What the Track Predictor takes and gives (issue 12), free of LibTorch: per view the current
// image, the masks of the subgoal's two instances x and y, and the points to follow (seeded in
// those masks); for both views the relation change r -> r' (or, for the language-conditioned
// baseline, the instruction). Out: each point's position for steps 1..H and its visibility.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tts::track {

inline constexpr int kNumViews = 2;  // 0 = third_person, 1 = eye_in_hand
inline constexpr const char* kViewNames[kNumViews] = {"third_person", "eye_in_hand"};

// One view at the current frame. Images are row-major, row 0 at the top, size px x px.
struct TrackViewInput {
  std::vector<uint8_t> rgb;     // px * px * 3
  std::vector<uint8_t> mask_x;  // px * px, 1 = the subgoal's subject x
  std::vector<uint8_t> mask_y;  // px * px, 1 = its object y
  // Q points: position now (px, u right, v down, pixel centres at +0.5), which instance it
  // lies on (0 = x, 1 = y) and whether it is a point at all (0: absent, e.g. not visible now;
  // its outputs are meaningless and it is left out of attention and losses).
  std::vector<float> uv;  // Q * 2
  std::vector<int8_t> role;
  std::vector<uint8_t> present;
  // Optional (empty = unknown for all): each point's motion over the last step, px (its position
  // now minus one step before, from tracking the previous frame), and whether it is known.
  std::vector<float> velocity;          // Q * 2
  std::vector<uint8_t> velocity_known;  // Q
  int points() const { return static_cast<int>(role.size()); }
};

struct TrackInput {
  std::array<TrackViewInput, kNumViews> views;
  int relation_from = 0;    // code of r (common/relations/vocabulary.h)
  int relation_to = 0;      // code of r'
  std::string instruction;  // read only by the language-conditioned model
};

struct TrackViewOutput {
  int horizon = 0, points = 0;
  std::vector<float> uv;       // points * horizon * 2, px: point q at step h is [(q*H + h)*2]
  std::vector<float> visible;  // points * horizon, probability
};

struct TrackOutput {
  std::array<TrackViewOutput, kNumViews> views;
};

// Throws std::invalid_argument naming the view and field when sizes disagree with image_px.
void CheckTrackInput(const TrackInput& input, int image_px);

// The language model's words: lower-case alphanumeric runs of `text`, each hashed into one of
// `buckets` (FNV-1a), as counts.
std::vector<float> BagOfWords(const std::string& text, int buckets);

}  // namespace tts::track
