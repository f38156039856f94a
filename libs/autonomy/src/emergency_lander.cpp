#include "aerie/autonomy/emergency_lander.hpp"

#include <cmath>

namespace aerie::autonomy {

using Eigen::Vector3d;

void EmergencyLander::start(Timestamp t, bool wind) {
  since_ = t;
  speed_mps_ = wind ? p_.wind_descent_speed_mps : p_.descent_speed_mps;
  element_ = 0;
  still_s_ = 0.0;
  begin("descend");
}

void EmergencyLander::step(const VehicleInputs& in, VehicleCommands& cmd) {
  if (!active()) return;
  if (element_ == 0) {
    cmd.stop_trajectories();
    cmd.set_camera(false);
    // Straight down at the descent speed, far enough to reach any ground
    // below (the terrain height here is unknown); touchdown ends it.
    const Vector3d from = in.reference.p_WB;
    element_ =
        cmd.fly(planner_.line(from, from - Vector3d(0, 0, 200.0), speed_mps_, in.reference.yaw),
                guidance::ElementType::kSingle, "emergency descent");
    return;
  }
  // Touchdown: the descent stopped, |v_z| < 0.1 m/s once it is under way,
  // held 0.5 s. (The paper's test is on |v|; in a wind the vehicle cannot
  // hold against, it slides along the ground and |v| never falls.)
  const bool underway = (in.t - since_).seconds() > 3.0;
  still_s_ =
      underway && std::abs(in.state.v_WB.z()) < p_.touchdown_speed_mps ? still_s_ + 0.05 : 0.0;
  if (still_s_ >= 0.5) {
    cmd.stop_trajectories();
    cmd.disarm();
    succeed("down in place");
  }
}

}  // namespace aerie::autonomy
