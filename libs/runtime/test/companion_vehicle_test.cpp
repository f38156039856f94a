// The vehicle as the companion computer sees it: the autopilot's battery
// reports become samples, its charge state the charger's, and camera frames
// from the sitl:// channel are handed on only once the companion's clock
// (the autopilot's) has reached them, and only while the camera is on.

#include "aerie/runtime/companion_vehicle.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace ap = aerie::autopilot;
namespace co = aerie::companion;
namespace ml = aerie::mavlink;
namespace rt = aerie::runtime;
using aerie::Timestamp;

namespace {

constexpr ml::Endpoint kAutopilot{1, 1};

aerie::msgs::CameraFrame frame(double t_s) {
  aerie::msgs::CameraFrame f;
  f.t = Timestamp::from_seconds(t_s);
  f.image.width_px = 4;
  f.image.height_px = 2;
  f.image.pixels.assign(8, 100);
  return f;
}

}  // namespace

TEST(CompanionVehicle, BatteryAndChargerComeFromTheAutopilotsReports) {
  co::TelemetryReader reader;
  ml::Heartbeat hb;
  hb.autopilot = ml::kAutopilotPx4;
  reader.on_message(hb, kAutopilot, 0.0);
  rt::SitlCameraSource no_camera("127.0.0.1", 9);  // nobody listens there
  rt::CompanionVehicle v(reader.view(), no_camera);
  EXPECT_TRUE(v.take_battery(Timestamp::from_seconds(1)).empty()) << "no report yet";

  ml::BatteryStatus b;
  b.voltages[0] = 16'100;
  b.current_battery = 1'250;  // 12.5 A out
  reader.on_message(b, kAutopilot, 0.1);
  const auto first = v.take_battery(Timestamp::from_seconds(2));
  ASSERT_EQ(first.size(), 1u);
  EXPECT_DOUBLE_EQ(first[0].voltage_v, 16.1);
  EXPECT_DOUBLE_EQ(first[0].current_a, 12.5);
  EXPECT_EQ(first[0].t, Timestamp::from_seconds(2));
  EXPECT_TRUE(v.take_battery(Timestamp::from_seconds(3)).empty())
      << "the same report, no new sample";
  const auto idle = v.take_charger(Timestamp::from_seconds(3));
  ASSERT_EQ(idle.size(), 1u);
  EXPECT_EQ(idle[0].state, aerie::msgs::ChargerState::kDisconnected);
  EXPECT_TRUE(v.take_charger(Timestamp::from_seconds(4)).empty());

  b.current_battery = -310;  // 3.1 A in
  b.charge_state = 7;        // MAV_BATTERY_CHARGE_STATE_CHARGING
  reader.on_message(b, kAutopilot, 0.2);
  const auto charging = v.take_charger(Timestamp::from_seconds(5));
  ASSERT_EQ(charging.size(), 1u);
  EXPECT_EQ(charging[0].state, aerie::msgs::ChargerState::kConstantCurrent);
  EXPECT_DOUBLE_EQ(charging[0].current_a, 3.1);
  EXPECT_EQ(v.take_battery(Timestamp::from_seconds(5)).size(), 1u);
}

TEST(CompanionVehicle, FramesWaitForTheClockAndTheCamera) {
  auto server = ap::CameraChannelServer::listen("127.0.0.1", 0);
  ASSERT_TRUE(server.ok()) << server.error().message;
  rt::SitlCameraSource reader("127.0.0.1", (*server)->port());
  co::TelemetryReader telemetry;
  rt::CompanionVehicle v(telemetry.view(), reader);
  EXPECT_TRUE(v.take_camera(Timestamp::from_seconds(1)).empty());  // connects
  for (int i = 0; i < 100 && !(*server)->connected(); ++i) {
    (*server)->service();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE((*server)->connected());
  auto send = [&](double t_s) {
    (*server)->send(frame(t_s));
    for (int i = 0; i < 20; ++i) (*server)->service();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  send(1.0);
  EXPECT_TRUE(v.take_camera(Timestamp::from_seconds(1.5)).empty()) << "camera off: dropped";
  v.set_camera(true);
  send(2.0);
  send(2.2);
  const auto early = v.take_camera(Timestamp::from_seconds(2.1));
  ASSERT_EQ(early.size(), 1u) << "the 2.2 s frame waits for the clock";
  EXPECT_EQ(early[0].t, Timestamp::from_seconds(2.0));
  const auto later = v.take_camera(Timestamp::from_seconds(2.3));
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].t, Timestamp::from_seconds(2.2));
}
