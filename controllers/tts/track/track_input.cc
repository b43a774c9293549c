#include "controllers/tts/track/track_input.h"

#include <cctype>
#include <stdexcept>

namespace tts::track {

void CheckTrackInput(const TrackInput& in, int px) {
  for (int v = 0; v < kNumViews; ++v) {
    const auto& w = in.views[v];
    const std::string where = std::string("track input, view ") + kViewNames[v] + ": ";
    const size_t pixels = static_cast<size_t>(px) * px;
    if (w.rgb.size() != pixels * 3) {
      throw std::invalid_argument(where + "rgb has " + std::to_string(w.rgb.size()) + " bytes, expected " +
                                  std::to_string(pixels * 3) + " (" + std::to_string(px) + "x" + std::to_string(px) +
                                  "x3)");
    }
    if (w.mask_x.size() != pixels || w.mask_y.size() != pixels) {
      throw std::invalid_argument(where + "mask_x/mask_y must have " + std::to_string(pixels) + " entries");
    }
    const size_t q = w.role.size();
    if (w.uv.size() != 2 * q || w.present.size() != q) {
      throw std::invalid_argument(where + "uv must have 2 x " + std::to_string(q) + " and present " +
                                  std::to_string(q) + " entries (one per role)");
    }
    if (!(w.velocity.empty() && w.velocity_known.empty()) &&
        (w.velocity.size() != 2 * q || w.velocity_known.size() != q)) {
      throw std::invalid_argument(where + "velocity/velocity_known must be empty or have 2 x " + std::to_string(q) +
                                  " and " + std::to_string(q) + " entries");
    }
    for (int8_t r : w.role) {
      if (r != 0 && r != 1) throw std::invalid_argument(where + "role must be 0 (on x) or 1 (on y)");
    }
  }
}

std::vector<float> BagOfWords(const std::string& text, int buckets) {
  std::vector<float> bag(static_cast<size_t>(buckets), 0.0f);
  uint64_t h = 0;
  bool in_word = false;
  auto flush = [&] {
    if (in_word) bag[h % static_cast<uint64_t>(buckets)] += 1.0f;
    in_word = false;
  };
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '_') {
      if (!in_word) h = 0xcbf29ce484222325ull;
      in_word = true;
      h = (h ^ static_cast<uint64_t>(std::tolower(c))) * 0x100000001b3ull;
    } else {
      flush();
    }
  }
  flush();
  return bag;
}

}  // namespace tts::track
