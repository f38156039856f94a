#include "aerie/sim/dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "sim_test_support.hpp"

namespace {

using aerie::geometry::kGravity;
using aerie::sim::BodyState;
using aerie::sim::Dynamics;
using aerie::sim::DynamicsInput;
using aerie::sim::VehicleModel;
using Eigen::Vector3d;

VehicleModel model() {
  return aerie::sim::testing::default_vehicle().model;
}

BodyState airborne(double height = 50.0) {
  BodyState s;
  s.p_WB = Vector3d(0, 0, height);
  return s;
}

TEST(Dynamics, ThrustEqualsWeightAtHoverRotorSpeed) {
  const VehicleModel m = model();
  const Dynamics d(m, kGravity);
  BodyState s = airborne();
  DynamicsInput in;
  const double w = m.hover_speed_radps(kGravity);
  for (int i = 0; i < 4; ++i) s.rotor_speed_radps[i] = in.rotor_target_radps[i] = w;
  const auto r = d.rates(s, in);
  EXPECT_NEAR(r.a_WB.norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.dw_WB_B.norm(), 0.0, 1e-12);  // yaw torques cancel
  EXPECT_NEAR(4 * m.thrust_coefficient * w * w, m.mass_kg * kGravity, 1e-9);
  // Held for 10 s the vehicle stays put.
  for (int k = 0; k < 10000; ++k) d.step(s, in, 1e-3);
  EXPECT_LT((s.p_WB - Vector3d(0, 0, 50)).norm(), 1e-9);
  EXPECT_GT(m.thrust_to_weight(kGravity), 1.5);
}

TEST(Dynamics, FreeFallMatchesGravity) {
  VehicleModel m = model();
  m.drag_area_m2.setZero();
  const Dynamics d(m, kGravity);
  BodyState s = airborne(100.0);
  for (int k = 0; k < 3000; ++k) d.step(s, DynamicsInput{}, 1e-3);
  EXPECT_NEAR(s.v_WB.z(), -kGravity * 3.0, 1e-9);
  EXPECT_NEAR(s.p_WB.z(), 100.0 - 0.5 * kGravity * 9.0, 1e-9);
}

TEST(Dynamics, TorqueFreeRotationConservesEnergyAndMomentum) {
  VehicleModel m = model();
  m.inertia_kgm2 = Vector3d(0.012, 0.02, 0.03);  // asymmetric: the motion is a real tumble
  m.drag_area_m2.setZero();
  const Dynamics d(m, 0.0);  // in orbit: nothing but the rotation
  BodyState s = airborne();
  s.w_WB_B = Vector3d(3.0, 0.2, -1.0);
  auto energy = [&](const BodyState& x) {
    return 0.5 * x.w_WB_B.dot(m.inertia_kgm2.cwiseProduct(x.w_WB_B));
  };
  auto momentum_W = [&](const BodyState& x) {
    return Vector3d(x.q_WB * m.inertia_kgm2.cwiseProduct(x.w_WB_B));
  };
  const double e0 = energy(s);
  const Vector3d l0 = momentum_W(s);
  for (int k = 0; k < 10000; ++k) d.step(s, DynamicsInput{}, 1e-3);
  EXPECT_NEAR(energy(s) / e0, 1.0, 1e-8);
  EXPECT_LT((momentum_W(s) - l0).norm() / l0.norm(), 1e-8);
  EXPECT_GT((s.w_WB_B - Vector3d(3.0, 0.2, -1.0)).norm(), 0.1);  // it did tumble
}

TEST(Dynamics, RotorSpinUpConservesAngularMomentumAndYawTorqueAcceleratesAsExpected) {
  // Internal torque only (no air: the rotors exert no aerodynamic torque).
  VehicleModel vac = model();
  vac.thrust_coefficient = 1e-30;
  vac.drag_area_m2.setZero();
  vac.rotor_drag_coefficient = 0.0;
  const Dynamics d(vac, kGravity);
  BodyState s = airborne();
  DynamicsInput in;
  in.rotor_target_radps = {0.0, 600.0, 0.0, 0.0};  // spin up one ccw rotor
  auto l_z = [&](const BodyState& x) {
    double h = vac.inertia_kgm2.z() * x.w_WB_B.z();
    for (int i = 0; i < 4; ++i)
      h += vac.rotors[i].spin * vac.rotor_inertia_kgm2 * x.rotor_speed_radps[i];
    return h;
  };
  for (int k = 0; k < 500; ++k) d.step(s, in, 1e-3);
  EXPECT_NEAR(l_z(s), 0.0, 1e-12);
  EXPECT_LT(s.w_WB_B.z(), -0.5);  // the body counter-rotates

  // With air, a yaw torque from unequal rotor pairs: w_dot_z = tau_z / I_zz once steady.
  const VehicleModel m = model();
  const Dynamics dyn(m, kGravity);
  BodyState h = airborne();
  DynamicsInput hin;
  const double w0 = m.hover_speed_radps(kGravity);
  const std::array<double, 4> speeds = {w0 * 1.05, w0 * 0.95, w0 * 1.05, w0 * 0.95};
  for (int i = 0; i < 4; ++i) h.rotor_speed_radps[i] = hin.rotor_target_radps[i] = speeds[i];
  double tau_z = 0.0;
  for (int i = 0; i < 4; ++i) {
    tau_z -=
        m.rotors[i].spin * m.moment_coefficient_m * m.thrust_coefficient * speeds[i] * speeds[i];
  }
  const auto r = dyn.rates(h, hin);
  EXPECT_NEAR(r.dw_WB_B.z(), tau_z / m.inertia_kgm2.z(), 1e-9);
  EXPECT_GT(tau_z, 0.0);  // cw rotors faster -> body turns ccw
  // As it turns, the in-plane air speed of each rotor hub (w x r) brings rotor
  // drag, a yaw damping b = c_rd r^2 sum(w_i): w_z(t) = tau/b (1 - exp(-b t / I)).
  for (int k = 0; k < 1000; ++k) dyn.step(h, hin, 1e-3);
  const double r2 = m.rotors[0].p_B.head<2>().squaredNorm();
  const double b = m.rotor_drag_coefficient * r2 * (speeds[0] + speeds[1] + speeds[2] + speeds[3]);
  EXPECT_NEAR(h.w_WB_B.z(), tau_z / b * (1.0 - std::exp(-b * 1.0 / m.inertia_kgm2.z())), 1e-4);
}

TEST(Dynamics, DragGivesTheTerminalVelocityInWind) {
  const VehicleModel m = model();
  const Dynamics d(m, kGravity);
  BodyState s = airborne(5000.0);
  DynamicsInput in;
  in.wind_W = Vector3d(6.0, -2.0, 0.0);
  const double T = 60.0;
  for (int k = 0; k < 60000; ++k) d.step(s, in, 1e-3);
  // Vertically drag balances weight: v_t = sqrt(m g / k_z).
  const double k_z = 0.5 * m.air_density_kgpm3 * m.drag_area_m2.z();
  EXPECT_NEAR(-s.v_WB.z(), std::sqrt(m.mass_kg * kGravity / k_z), 1e-3);
  // Horizontally the air drags the vehicle along; per axis du/dt = -(k/m)|u|u
  // for the air-relative speed u, so u(t) = u0 / (1 + k |u0| t / m).
  const double k_x = 0.5 * m.air_density_kgpm3 * m.drag_area_m2.x();
  const double u_x = -6.0 / (1.0 + k_x * 6.0 * T / m.mass_kg);
  const double u_y = 2.0 / (1.0 + k_x * 2.0 * T / m.mass_kg);
  EXPECT_NEAR(s.v_WB.x() - 6.0, u_x, 1e-6);
  EXPECT_NEAR(s.v_WB.y() + 2.0, u_y, 1e-6);
}

}  // namespace
