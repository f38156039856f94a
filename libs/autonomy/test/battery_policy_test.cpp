// The engine's battery monitor and policy, fed by a Thevenin pack model
// written here (OCV(soc) - R0 I - V1, V1' = (R1 I - V1) / tau).

#include "aerie/autonomy/battery_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using aerie::Timestamp;
using aerie::autonomy::BatteryMonitor;
using aerie::autonomy::BatteryPolicy;
using aerie::autonomy::BatteryPolicyParams;

BatteryPolicyParams params() {
  BatteryPolicyParams p;
  p.capacity_ah = 6.2;
  p.cells = 3;
  p.ocv_per_cell = {0.0,  3.27, 0.05, 3.61, 0.10, 3.69, 0.20, 3.73, 0.30, 3.77, 0.40, 3.79,
                    0.50, 3.82, 0.60, 3.87, 0.70, 3.92, 0.80, 3.97, 0.90, 4.06, 1.0,  4.20};
  p.series_resistance_ohm = 0.03;
  p.polarization_resistance_ohm = 0.015;
  p.polarization_time_constant_s = 30.0;
  p.reserve_fraction = 0.15;
  p.critical_fraction = 0.08;
  p.critical_v_per_cell = 3.7;
  p.search_allowance_s = 90.0;
  p.landing_allowance_s = 60.0;
  return p;
}

// The pack the monitor watches, with an optional extra series resistance.
struct Pack {
  BatteryPolicyParams p = params();
  double soc = 1.0, v1 = 0.0, added_ohm = 0.0;
  double ocv_cell(double s) const {
    const auto& t = p.ocv_per_cell;
    for (size_t i = 2; i < t.size(); i += 2) {
      if (s <= t[i]) return t[i - 1] + (s - t[i - 2]) / (t[i] - t[i - 2]) * (t[i + 1] - t[i - 1]);
    }
    return t.back();
  }
  aerie::msgs::BatteryStatus draw(double t, double current, double dt) {
    soc -= current * dt / (p.capacity_ah * 3600.0);
    const double d = std::exp(-dt / p.polarization_time_constant_s);
    v1 = v1 * d + p.polarization_resistance_ohm * current * (1.0 - d);
    aerie::msgs::BatteryStatus b;
    b.t = Timestamp::from_seconds(t);
    b.current_a = current;
    b.voltage_v = 3.0 * ocv_cell(soc) - (p.series_resistance_ohm + added_ohm) * current - v1;
    return b;
  }
};

TEST(BatteryMonitor, CountsTheChargeFromTheRestVoltage) {
  Pack pack;
  pack.soc = 0.75;
  BatteryMonitor m(params());
  double t = 0.0;
  m.update(Timestamp::from_seconds(t), pack.draw(t, 0.0, 0.1), std::nullopt, false);
  EXPECT_NEAR(m.soc(), 0.75, 0.01);  // from the OCV table
  for (int i = 0; i < 3000; ++i) {
    t += 0.1;
    m.update(Timestamp::from_seconds(t), pack.draw(t, 25.0, 0.1), std::nullopt, true);
  }
  EXPECT_NEAR(m.soc(), pack.soc, 0.011);
  EXPECT_NEAR(m.flight_power_w(), 25.0 * pack.draw(t, 25.0, 0.0).voltage_v, 5.0);
}

TEST(BatteryMonitor, CompensatedVoltageFollowsTheOcvThroughLoadSteps) {
  Pack pack;
  pack.soc = 0.6;
  BatteryMonitor m(params());
  double t = 0.0;
  m.update(Timestamp::from_seconds(t), pack.draw(t, 0.0, 0.1), std::nullopt, false);  // at rest
  double worst = 0.0;
  for (int i = 0; i < 2400; ++i) {
    t += 0.1;
    const double current = (i / 300) % 2 == 0 ? 45.0 : 20.0;  // 30 s steps
    m.update(Timestamp::from_seconds(t), pack.draw(t, current, 0.1), std::nullopt, true);
    if (i > 0)
      worst = std::max(worst, std::abs(m.compensated_voltage_per_cell() - pack.ocv_cell(pack.soc)));
  }
  // The loaded voltage sags 0.3-0.7 V per cell; the compensation leaves mV.
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(m.voltage_per_cell(), pack.ocv_cell(pack.soc) - 0.2);
}

TEST(BatteryPolicy, LowWhenTheWayHomeNoLongerFitsWithTheReserve) {
  Pack pack;
  pack.soc = 0.5;
  BatteryMonitor m(params());
  BatteryPolicy policy(params(), 2.0, 4.0);
  double t = 0.0;
  m.update(Timestamp::from_seconds(t), pack.draw(t, 0.0, 0.1), std::nullopt, false);  // at rest
  for (int i = 0; i < 300; ++i) {
    t += 0.1;
    m.update(Timestamp::from_seconds(t), pack.draw(t, 22.0, 0.1), std::nullopt, true);
  }
  const auto near = policy.assess(Timestamp::from_seconds(t), m, 10.0, 6.0);
  // ~250 W for 5 + 2 + 150 s is ~0.16 of the pack: 0.5 covers it and the reserve.
  EXPECT_FALSE(near.low);
  EXPECT_NEAR(near.needed_fraction, m.flight_power_w() * 157.0 / 3600.0 / (6.2 * 3 * 3.7), 1e-9);
  const auto far = policy.assess(Timestamp::from_seconds(t), m, 700.0, 6.0);
  EXPECT_TRUE(far.low);  // 350 s more of flight
  EXPECT_FALSE(far.critical);
}

TEST(BatteryPolicy, CriticalOnADamagedCellButNotOnAHeavyLoad) {
  // A healthy pack at 60 % under a 50 A load sags to 3.1 V per cell: not critical.
  Pack healthy;
  healthy.soc = 0.6;
  BatteryMonitor m(params());
  BatteryPolicy policy(params(), 2.0, 4.0);
  double t = 0.0;
  m.update(Timestamp::from_seconds(t), healthy.draw(t, 0.0, 0.1), std::nullopt, false);  // at rest
  bool critical = false;
  for (int i = 0; i < 1200; ++i) {
    t += 0.1;
    m.update(Timestamp::from_seconds(t), healthy.draw(t, 50.0, 0.1), std::nullopt, true);
    critical = critical || policy.assess(Timestamp::from_seconds(t), m, 0.0, 4.0).critical;
  }
  EXPECT_LT(m.voltage_per_cell(), 3.2);
  EXPECT_FALSE(critical);
  // 40 mOhm more (a loose connector): the compensated voltage drops below 3.7 V.
  Pack damaged;
  damaged.soc = 0.8;
  damaged.added_ohm = 0.04;
  BatteryMonitor d(params());
  BatteryPolicy dp(params(), 2.0, 4.0);
  t = 0.0;
  d.update(Timestamp::from_seconds(t), damaged.draw(t, 0.0, 0.1), std::nullopt, false);  // at rest
  double first = -1.0;
  for (int i = 0; i < 200 && first < 0.0; ++i) {
    t += 0.1;
    d.update(Timestamp::from_seconds(t), damaged.draw(t, 25.0, 0.1), std::nullopt, true);
    if (dp.assess(Timestamp::from_seconds(t), d, 0.0, 4.0).critical) first = t;
  }
  // Held for 2 s before it counts.
  EXPECT_GE(first, 2.0);
  EXPECT_LT(first, 3.0);
}

TEST(BatteryPolicy, CriticalBelowTheCriticalFraction) {
  // The voltage floor off (0 V): the counted charge alone decides.
  BatteryPolicyParams p = params();
  p.critical_v_per_cell = 0.0;
  Pack pack;
  pack.soc = 0.085;
  BatteryMonitor m(p);
  BatteryPolicy policy(p, 2.0, 4.0);
  double t = 0.0;
  m.update(Timestamp::from_seconds(t), pack.draw(t, 0.0, 0.1), std::nullopt, false);
  EXPECT_FALSE(policy.assess(Timestamp::from_seconds(t), m, 0.0, 4.0).critical);
  double first = -1.0;
  for (int i = 0; i < 200 && first < 0.0; ++i) {
    t += 0.1;
    m.update(Timestamp::from_seconds(t), pack.draw(t, 22.0, 0.1), std::nullopt, true);
    if (policy.assess(Timestamp::from_seconds(t), m, 0.0, 4.0).critical) first = t;
  }
  // 0.5 % of 6.2 Ah at 22 A is 5.1 s.
  EXPECT_NEAR(first, 5.1, 0.3);
}

TEST(BatteryMonitor, TheChargerFillsTheCountAndFullMeansFull) {
  Pack pack;
  pack.soc = 0.5;
  BatteryMonitor m(params());
  m.update(Timestamp::from_seconds(0.0), pack.draw(0.0, 0.0, 0.1), std::nullopt, false);
  const double start = m.soc();
  aerie::msgs::ChargerStatus c;
  c.state = aerie::msgs::ChargerState::kConstantCurrent;
  c.current_a = 4.0;
  for (int i = 0; i <= 600; ++i) {
    c.t = Timestamp::from_seconds(0.5 * i);
    m.update(c.t, std::nullopt, c, false);
  }
  EXPECT_NEAR(m.soc() - start, 4.0 * 300.0 / (6.2 * 3600.0), 1e-3);
  c.state = aerie::msgs::ChargerState::kFull;
  c.t = Timestamp::from_seconds(400.0);
  m.update(c.t, std::nullopt, c, false);
  EXPECT_EQ(m.soc(), 1.0);
}

}  // namespace
