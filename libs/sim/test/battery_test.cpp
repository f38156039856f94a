#include "aerie/sim/battery.hpp"

#include <gtest/gtest.h>

#include "sim_test_support.hpp"

namespace {

using aerie::msgs::ChargerState;
using aerie::sim::Battery;

TEST(Battery, DeliversItsRatedCapacityAtRatedCurrent) {
  const auto v = aerie::sim::testing::default_vehicle();
  Battery b(v.battery, 1.0);
  const double rated = v.battery.capacity_ah;  // 1C
  double delivered = 0.0, t = 0.0;
  while (!b.empty() && t < 7200.0) {
    b.discharge_current(rated, 1.0);
    delivered += rated / 3600.0;
    t += 1.0;
  }
  EXPECT_NEAR(delivered / rated, 1.0, 0.05) << "delivered " << delivered << " Ah";
  EXPECT_LE(delivered, rated + rated / 3600.0);  // within the last 1 s step
}

TEST(Battery, SagsUnderLoadAndRecovers) {
  const auto v = aerie::sim::testing::default_vehicle();
  Battery b(v.battery, 0.8);
  const double ocv = b.open_circuit_voltage();
  b.discharge_current(20.0, 0.01);
  const double sag = ocv - b.terminal_voltage();
  EXPECT_NEAR(sag, 20.0 * v.battery.series_resistance_ohm, 0.01);  // instant I R0
  for (int k = 0; k < 600; ++k) b.discharge_current(20.0, 0.1);
  const double loaded = b.terminal_voltage();
  EXPECT_LT(loaded,
            b.open_circuit_voltage() - 20.0 * v.battery.series_resistance_ohm);  // + polarisation
  for (int k = 0; k < 3000; ++k) b.rest(0.1);
  EXPECT_NEAR(b.terminal_voltage(), b.open_circuit_voltage(), 1e-3);  // recovered at rest
  EXPECT_GT(b.terminal_voltage(), loaded + 0.5);
  // Power draw: P = V I.
  Battery p(v.battery, 0.8);
  const double i = p.discharge(200.0, 0.01);
  EXPECT_NEAR(p.terminal_voltage() * i, 200.0, 0.01);  // V moves slightly over the step
}

TEST(Battery, ChargesConstantCurrentThenConstantVoltageAndStopsAtFull) {
  const auto v = aerie::sim::testing::default_vehicle();
  Battery b(v.battery, 0.2);
  const double v_cv = v.charger.voltage_per_cell_v * v.battery.cells;
  bool saw_cc = false, saw_cv = false;
  double t = 0.0, last_cv_current = 1e9;
  ChargerState state = ChargerState::kConstantCurrent;
  while (state != ChargerState::kFull && t < 6 * 3600.0) {
    state = b.charge(v.charger, 1.0);
    t += 1.0;
    if (state == ChargerState::kConstantCurrent) {
      ASSERT_FALSE(saw_cv) << "CC after CV";
      saw_cc = true;
      EXPECT_NEAR(-b.current(), v.charger.current_a, 1e-12);
      EXPECT_LE(b.terminal_voltage(), v_cv + 0.005);
    } else if (state == ChargerState::kConstantVoltage) {
      saw_cv = true;
      EXPECT_NEAR(b.terminal_voltage(), v_cv, 0.005);   // held to 5 mV over 1 s steps
      EXPECT_LE(-b.current(), last_cv_current + 1e-9);  // tapering
      last_cv_current = -b.current();
    }
  }
  EXPECT_TRUE(saw_cc);
  EXPECT_TRUE(saw_cv);
  EXPECT_EQ(state, ChargerState::kFull);
  EXPECT_GT(b.state_of_charge(), 0.97);
  // 80 % of 6.2 Ah at 4 A is ~1.25 h of CC plus the CV tail.
  EXPECT_GT(t, 1.2 * 3600.0);
  EXPECT_LT(t, 2.5 * 3600.0);
}

TEST(Battery, CapacityLossRemovesCharge) {
  const auto v = aerie::sim::testing::default_vehicle();
  Battery b(v.battery, 0.5);
  const double before = b.open_circuit_voltage();
  b.lose_capacity(0.3);
  EXPECT_NEAR(b.capacity_ah(), 0.7 * v.battery.capacity_ah, 1e-12);
  EXPECT_NEAR(b.charge_ah(), 0.2 * v.battery.capacity_ah, 1e-12);
  EXPECT_LT(b.open_circuit_voltage(), before - 0.1);
}

}  // namespace
