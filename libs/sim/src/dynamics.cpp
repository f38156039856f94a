#include "aerie/sim/dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::sim {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// Below this tangential foot speed friction is linear in speed, which
// regularises Coulomb's law (and holds a resting vehicle still) [m/s].
constexpr double kStictionSpeed = 0.005;

struct Derivative {
  Vector3d p_dot, v_dot;
  Eigen::Vector4d q_dot;  // (x, y, z, w) as Eigen stores coefficients
  Vector3d w_dot;
  std::array<double, 4> rotor_dot;
};

BodyState add_scaled(const BodyState& s, const Derivative& d, double h) {
  BodyState out;
  out.p_WB = s.p_WB + h * d.p_dot;
  out.v_WB = s.v_WB + h * d.v_dot;
  out.q_WB.coeffs() = s.q_WB.coeffs() + h * d.q_dot;
  out.w_WB_B = s.w_WB_B + h * d.w_dot;
  for (int i = 0; i < 4; ++i)
    out.rotor_speed_radps[i] = s.rotor_speed_radps[i] + h * d.rotor_dot[i];
  return out;
}

}  // namespace

Dynamics::Dynamics(const VehicleModel& model, double gravity_mps2)
    : model_(model), g_(gravity_mps2), inv_inertia_(model.inertia_kgm2.cwiseInverse()) {}

BodyRates Dynamics::rates(const BodyState& s, const DynamicsInput& in) const {
  const VehicleModel& m = model_;
  BodyRates out;
  const Matrix3d R = s.q_WB.toRotationMatrix();
  const Vector3d& w = s.w_WB_B;
  const Vector3d v_air_B = R.transpose() * (s.v_WB - in.wind_W);

  Vector3d force_B = Vector3d::Zero();
  Vector3d torque_B = Vector3d::Zero();
  double h_rotors_z = 0.0, dh_rotors_z = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Rotor& rotor = m.rotors[i];
    const double speed = std::max(0.0, s.rotor_speed_radps[i]);
    const double target = in.rotor_target_radps[i];
    const double tau = target > speed ? m.time_constant_up_s : m.time_constant_down_s;
    out.rotor_accel[i] = (target - speed) / tau;

    const double thrust = m.thrust_coefficient * speed * speed * in.thrust_scale[i];
    const Vector3d v_rotor = v_air_B + w.cross(rotor.p_B);
    const Vector3d f(-m.rotor_drag_coefficient * speed * v_rotor.x(),
                     -m.rotor_drag_coefficient * speed * v_rotor.y(), thrust);
    force_B += f;
    torque_B += rotor.p_B.cross(f);
    torque_B.z() -= rotor.spin * m.moment_coefficient_m * thrust;
    h_rotors_z += rotor.spin * m.rotor_inertia_kgm2 * speed;
    dh_rotors_z += rotor.spin * m.rotor_inertia_kgm2 * out.rotor_accel[i];
  }
  // Quadratic body drag per body axis.
  const Vector3d drag_k = 0.5 * m.air_density_kgpm3 * m.drag_area_m2;
  force_B -= drag_k.cwiseProduct(v_air_B.cwiseAbs()).cwiseProduct(v_air_B);

  // Feet on the ground plane.
  Vector3d contact_W = Vector3d::Zero();
  for (const Vector3d& foot_B : m.feet_B) {
    const Vector3d p_foot = s.p_WB + R * foot_B;
    const double depth = in.ground_z_m - p_foot.z();
    if (depth <= 0.0) continue;
    const Vector3d v_foot = s.v_WB + R * w.cross(foot_B);
    const double normal =
        std::max(0.0, m.contact_stiffness_npm * depth - m.contact_damping_nspm * v_foot.z());
    if (normal <= 0.0) continue;
    ++out.feet_in_contact;
    const Eigen::Vector2d v_t = v_foot.head<2>();
    const Eigen::Vector2d friction = -m.friction_coefficient * normal * v_t /
                                     std::sqrt(v_t.squaredNorm() + kStictionSpeed * kStictionSpeed);
    const Vector3d f_W(friction.x(), friction.y(), normal);
    contact_W += f_W;
    torque_B += foot_B.cross(R.transpose() * f_W);
  }
  out.contact_force_W = contact_W;
  out.a_WB = (R * force_B + contact_W) / m.mass_kg - Vector3d(0.0, 0.0, g_);

  const Vector3d Iw = m.inertia_kgm2.cwiseProduct(w);
  const Vector3d h_total = Iw + Vector3d(0.0, 0.0, h_rotors_z);
  out.dw_WB_B =
      inv_inertia_.cwiseProduct(torque_B - w.cross(h_total) - Vector3d(0.0, 0.0, dh_rotors_z));
  return out;
}

void Dynamics::step(BodyState& s, const DynamicsInput& in, double dt) const {
  auto deriv = [&](const BodyState& x) {
    const BodyRates r = rates(x, in);
    Derivative d;
    d.p_dot = x.v_WB;
    d.v_dot = r.a_WB;
    const Quaterniond omega(0.0, x.w_WB_B.x(), x.w_WB_B.y(), x.w_WB_B.z());
    d.q_dot = 0.5 * (x.q_WB * omega).coeffs();
    d.w_dot = r.dw_WB_B;
    d.rotor_dot = r.rotor_accel;
    return d;
  };
  const Derivative k1 = deriv(s);
  const Derivative k2 = deriv(add_scaled(s, k1, 0.5 * dt));
  const Derivative k3 = deriv(add_scaled(s, k2, 0.5 * dt));
  const Derivative k4 = deriv(add_scaled(s, k3, dt));
  const double c = dt / 6.0;
  s.p_WB += c * (k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot);
  s.v_WB += c * (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot);
  s.q_WB.coeffs() += c * (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot);
  s.q_WB.normalize();
  s.w_WB_B += c * (k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot);
  for (int i = 0; i < 4; ++i) {
    const double next = s.rotor_speed_radps[i] + c * (k1.rotor_dot[i] + 2.0 * k2.rotor_dot[i] +
                                                      2.0 * k3.rotor_dot[i] + k4.rotor_dot[i]);
    s.rotor_speed_radps[i] = std::max(0.0, next);
  }
}

Vector3d Dynamics::specific_force_B(const BodyState& s, const BodyRates& r) const {
  return s.q_WB.conjugate() * (r.a_WB + Vector3d(0.0, 0.0, g_));
}

double Dynamics::rotor_power_w(const BodyState& s, const BodyRates& r) const {
  const VehicleModel& m = model_;
  double p = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double w = s.rotor_speed_radps[i];
    const double aero = m.moment_coefficient_m * m.thrust_coefficient * w * w * w;
    const double spin_up = m.rotor_inertia_kgm2 * w * r.rotor_accel[i];
    p += aero + std::max(0.0, spin_up);  // braking energy is not recovered
  }
  return p;
}

}  // namespace aerie::sim
