#pragma once
// Traces a square with the TCP from wherever it starts, in the horizontal plane of the base,
// holding the start orientation, dwelling at each corner and (optionally) closing and opening
// the gripper there. Proprioception only: no cameras, no ground truth. A scripted controller
// for rehearsing the hardware path (`tts run --backend franka` against the FCI emulator, then a
// real arm) with the same plug-in interface the learned controllers use.

#include "common/config/fields.h"
#include "controllers/controller.h"

namespace tts::controllers {

struct TcpSquareOptions {
  double side_m = 0.1;     // the square's edge; it extends along +x and +y of the base
  double speed_mps = 0.1;  // TCP speed along the edges
  double dwell_s = 0.5;    // pause at each corner
  bool gripper = true;     // close at one corner, open at the next
};

template <class V>
void DescribeFields(TcpSquareOptions& o, V& v) {
  v("side_m", o.side_m);
  v("speed_mps", o.speed_mps);
  v("dwell_s", o.dwell_s);
  v("gripper", o.gripper);
}

// Reads and checks the settings. Throws config::ConfigError naming the source and the key.
TcpSquareOptions ReadTcpSquareOptions(const config::ConfigNode& node);

class TcpSquareController final : public Controller {
 public:
  explicit TcpSquareController(const TcpSquareOptions& options) : options_(options) {}
  ControllerSpecs specs() const override;
  void Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) override;
  Action Step(const Observation& observation, StepReport* report) override;

 private:
  TcpSquareOptions options_;
  bool started_ = false;
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();
  double t0_s_ = 0.0;
  int last_corner_ = -1;
};

}  // namespace tts::controllers
