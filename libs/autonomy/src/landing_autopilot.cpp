#include "aerie/autonomy/landing_autopilot.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/spiral_search.hpp"
#include "aerie/vision/pad_filter.hpp"

namespace aerie::autonomy {

using Eigen::Vector3d;

namespace {
const char* name(int phase) {
  static const char* kNames[] = {"return", "look",   "search",  "converge",
                                 "align",  "settle", "descend", "climb_back"};
  return kNames[phase];
}
}  // namespace

LandingAutopilot::LandingAutopilot(const LandingParams& p, Planner planner)
    : p_(p),
      planner_(std::move(planner)),
      // The paper's touchdown thresholds (§7.5), with the thrust's.
      land_detector_(control::LandDetectorParams{p.touchdown_height_m, p.touchdown_speed_mps,
                                                 p.touchdown_thrust_fraction, p.touchdown_hold_s}) {
}

void LandingAutopilot::to(Phase p, Timestamp t) {
  phase_ = p;
  since_ = t;
  enter(name(static_cast<int>(p)));
}

void LandingAutopilot::start(const LandingGoal& goal, Timestamp t) {
  goal_ = goal;
  if (goal_.approach_altitude_m <= 0.0) goal_.approach_altitude_m = p_.approach_altitude_m;
  approaches_ = 0;
  blind_s_ = 0.0;
  searched_ = false;
  search_s_ = 0.0;
  element_ = 0;
  land_detector_.reset();
  last_step_ = t;
  begin("");
  to(Phase::kReturn, t);
}

void LandingAutopilot::abort(VehicleCommands& cmd) {
  if (active()) cmd.set_camera(false);
  Autopilot::abort(cmd);
}

bool LandingAutopilot::tag_seen_since(const VehicleInputs& in, Timestamp since) const {
  return in.last_tag_seen && *in.last_tag_seen >= since;
}

bool LandingAutopilot::pad_lost(const VehicleInputs& in) const {
  return !in.last_tag_seen || (in.t - *in.last_tag_seen).seconds() > p_.pad_lost_s;
}

Vector3d LandingAutopilot::landing_point_B(const VehicleInputs& in) const {
  // B at rest over the landing point: the RLS estimate once it has one.
  const Vector3d p_WP = in.pad && in.pad->initialised ? in.pad->p_WP : goal_.pad_p_WP;
  return p_WP + Vector3d(0, 0, goal_.rest_height_m);
}

void LandingAutopilot::restart_approach(const VehicleInputs& in, VehicleCommands& cmd,
                                        const std::string& why) {
  emit(Event::kApproachAborted);
  if (approaches_ >= p_.max_approaches) {
    emit(Event::kLandingFailed);
    cmd.set_camera(false);
    fail("landing failed after " + std::to_string(approaches_) + " approaches: " + why);
    return;
  }
  // Climb straight back to the alignment height and look again.
  cmd.stop_trajectories();
  const Vector3d here = in.reference.p_WB;
  const double top = landing_point_B(in).z() + p_.align_height_m - goal_.rest_height_m;
  element_ = cmd.fly(planner_.line(here, Vector3d(here.x(), here.y(), std::max(top, here.z())),
                                   p_.climb_back_speed_mps, in.reference.yaw),
                     guidance::ElementType::kSingle, "climb back");
  to(Phase::kClimbBack, in.t);
}

void LandingAutopilot::step(const VehicleInputs& in, VehicleCommands& cmd) {
  if (!active()) return;
  const double dwell = (in.t - since_).seconds();
  // The time since the last step, from the timestamps.
  const double dt = std::max(0.0, (in.t - last_step_).seconds());
  last_step_ = in.t;
  const double yaw = in.reference.yaw;
  switch (phase_) {
    case Phase::kReturn: {
      if (element_ == 0) {
        msgs::TrajectoryPoint goal;
        goal.p_WB = goal_.home_p_WB + Vector3d(0, 0, goal_.approach_altitude_m);
        goal.yaw = yaw;
        element_ = cmd.fly(planner_.transfer(in.reference, goal), guidance::ElementType::kSingle,
                           "return");
        cmd.reset_pad_filter();
        return;
      }
      if (!finished(in, element_)) return;
      cmd.set_camera(true);
      to(Phase::kLook, in.t);
      return;
    }
    case Phase::kLook:
      if ((camera_failing_ || in.camera_rate_hz <= 0.0) && !tag_seen_since(in, since_)) {
        // A search with a blind camera would fly the spiral past the pad
        // unseen: hold here, the look starting over, until frames return
        // (no frame yet, or too few: the health monitor's camera_rate_low).
        blind_s_ += dt;
        since_ = in.t;
        if (blind_s_ > p_.camera_wait_s) {
          cmd.set_camera(false);
          fail("the camera gave too few frames for " + std::to_string(p_.camera_wait_s) +
               " s: the pad cannot be looked for");
        }
        return;
      }
      if (tag_seen_since(in, since_)) {
        emit(Event::kPadFound);
        to(Phase::kConverge, in.t);
      } else if (dwell >= p_.look_s) {
        guidance::SpiralSearchParams sp = p_.search;
        auto spiral = guidance::build_spiral_search(goal_.pad_p_WP, yaw, sp, planner_.limits,
                                                    planner_.planner);
        if (!spiral) {
          cmd.set_camera(false);
          fail("the spiral search cannot be planned: " + spiral.error().message);
          return;
        }
        auto s = std::make_shared<const guidance::Trajectory>(std::move(spiral).value());
        cmd.fly(planner_.transfer(in.reference, s->front()), guidance::ElementType::kSingle,
                "to search");
        element_ = cmd.fly(s, guidance::ElementType::kSingle, "spiral search");
        searched_ = true;
        to(Phase::kSearch, in.t);
      }
      return;
    case Phase::kSearch:
      search_s_ += dt;
      if (tag_seen_since(in, since_)) {
        emit(Event::kPadFound);
        cmd.stop_trajectories();
        to(Phase::kConverge, in.t);
      } else if (finished(in, element_)) {
        emit(Event::kPadNotFound);
        cmd.set_camera(false);
        fail("the spiral search ended without a tag in view");
      }
      return;
    case Phase::kConverge:
      if (in.pad && in.pad->converged) {
        // §4.1.2: the camera straight above the landing frame, looking down.
        const vision::AlignedPose a =
            vision::landing_alignment(in.pad->p_WP, in.pad->yaw, goal_.q_BC, p_.align_height_m);
        align_yaw_ = geometry::yaw_of(a.q_WB);
        align_p_WB_ = Vector3d(a.p_WB.x(), a.p_WB.y(), in.pad->p_WP.z() + p_.align_height_m);
        msgs::TrajectoryPoint goal;
        goal.p_WB = align_p_WB_;
        goal.yaw = align_yaw_;
        cmd.stop_trajectories();  // a move over the pad may still be playing
        element_ =
            cmd.fly(planner_.transfer(in.reference, goal), guidance::ElementType::kSingle, "align");
        to(Phase::kAlign, in.t);
      } else if (pad_lost(in) && dwell > p_.pad_lost_s) {
        emit(Event::kPadLost);
        to(Phase::kLook, in.t);
      } else if (in.pad && in.pad->initialised && finished(in, element_)) {
        // Seen at the edge of the view (a search): move over the pad while the
        // estimate converges, so that it stays in view.
        const Vector3d above(in.pad->p_WP.x(), in.pad->p_WP.y(), in.reference.p_WB.z());
        if ((above - in.reference.p_WB).head<2>().norm() > p_.centre_distance_m) {
          msgs::TrajectoryPoint goal;
          goal.p_WB = above;
          goal.yaw = yaw;
          element_ = cmd.fly(planner_.transfer(in.reference, goal), guidance::ElementType::kSingle,
                             "over the pad");
        }
      } else if (dwell > p_.converge_timeout_s) {
        restart_approach(in, cmd, "the pad estimate did not converge");
      }
      return;
    case Phase::kAlign:
      if (pad_lost(in)) {
        emit(Event::kPadLost);
        restart_approach(in, cmd, "pad lost while aligning");
      } else if (finished(in, element_)) {
        to(Phase::kSettle, in.t);
      }
      return;
    case Phase::kSettle: {
      const Vector3d target = landing_point_B(in);
      const double err = (in.state.p_WB - target).head<2>().norm();
      // How far the pad estimate has moved since the alignment was planned
      // (it still settles after converging, e.g. while pad fixes re-localise
      // the vehicle): the vehicle holds a point no longer over the pad.
      const double moved = (align_p_WB_ - target).head<2>().norm();
      if (pad_lost(in)) {
        emit(Event::kPadLost);
        restart_approach(in, cmd, "pad lost while settling");
      } else if ((err > p_.realign_factor * p_.align_tolerance_m || moved > p_.align_tolerance_m) &&
                 dwell > p_.realign_after_s) {
        // The pad estimate has moved: align again on it.
        to(Phase::kConverge, in.t);
      } else if (err <= p_.align_tolerance_m && dwell >= p_.align_settle_s) {
        const Vector3d top(target.x(), target.y(), in.reference.p_WB.z());
        // Through the landing point: the descent does not slow before the feet touch.
        const Vector3d bottom = target - Vector3d(0, 0, p_.descent_overshoot_m);
        element_ = cmd.fly(planner_.line(top, bottom, p_.descent_speed_mps, align_yaw_),
                           guidance::ElementType::kSingle, "descent");
        land_detector_.reset();
        descent_ended_.reset();
        ++approaches_;  // an approach is a descent attempt
        to(Phase::kDescend, in.t);
      } else if (dwell > p_.settle_timeout_s) {
        restart_approach(in, cmd, "could not settle over the landing point");
      }
      return;
    }
    case Phase::kDescend: {
      const Vector3d target = landing_point_B(in);
      const double height = in.state.p_WB.z() - target.z();
      const double lateral = (in.state.p_WB - target).head<2>().norm();
      if (land_detector_.update(dt, in.state, target.z(), in.thrust_mps2, in.hover_thrust_mps2)) {
        cmd.disarm();
        cmd.stop_trajectories();
        cmd.set_camera(false);
        succeed("touchdown " + std::to_string(lateral) + " m from the landing point (estimated)");
        return;
      }
      // At the decision height: commit or abort.
      if (height < p_.decision_height_m + p_.decision_band_m &&
          height > p_.decision_height_m - p_.decision_band_m && lateral > p_.lateral_tolerance_m) {
        restart_approach(in, cmd,
                         "lateral error " + std::to_string(lateral) + " m at the decision height");
      } else if (height > p_.decision_height_m && pad_lost(in)) {
        emit(Event::kPadLost);
        restart_approach(in, cmd, "pad lost in the descent");
      } else if (finished(in, element_)) {
        // The line ran through the landing point, and still no touchdown:
        // the pad estimate it was planned on has moved (it is refined all
        // the way down). Without this the vehicle would hover at the line's
        // end until the battery runs out.
        if (!descent_ended_) descent_ended_ = in.t;
        if ((in.t - *descent_ended_).seconds() > p_.touchdown_timeout_s) {
          restart_approach(in, cmd,
                           "no touchdown " + std::to_string(p_.touchdown_timeout_s) +
                               " s after the descent ended " + std::to_string(height) +
                               " m above the landing point");
        }
      }
      return;
    }
    case Phase::kClimbBack:
      if (finished(in, element_)) to(Phase::kLook, in.t);
      return;
  }
}

}  // namespace aerie::autonomy
