// `aerie sim --autopilot` over real UDP and TCP on the loopback: the
// simulated vehicle behind the PX4-like fixture (runtime/autopilot_sitl.hpp),
// paced at real time, and a companion computer's side written with the
// codec alone. The companion streams setpoints, is refused OFFBOARD before
// the stream is a second old, enters it, arms once the fixture's estimator
// is ready, climbs 2 m, reads camera frames on the sitl:// channel and then
// goes silent: the offboard-loss failsafe lands the vehicle on the pad and
// disarms it, as PX4's documentation says (COM_OF_LOSS_T, COM_OBL_RC_ACT,
// COM_DISARM_LAND).

#include "aerie/runtime/autopilot_sitl.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <variant>

#include "aerie/autopilot/sitl_camera.hpp"
#include "aerie/mavlink/local_ned.hpp"
#include "aerie/sim/scenario.hpp"

namespace ml = aerie::mavlink;
namespace rt = aerie::runtime;
using Clock = std::chrono::steady_clock;

namespace {

struct Heard {
  std::optional<ml::Heartbeat> heartbeat;
  std::optional<ml::LocalPositionNed> position;
  std::vector<ml::CommandAck> acks;
  std::vector<std::string> texts;
};

class Companion {
 public:
  explicit Companion(uint16_t port) {
    ml::LinkAddress a;
    a.kind = ml::LinkAddress::Kind::kUdpOut;
    a.host = "127.0.0.1";
    a.port = port;
    link_ = ml::UdpTransport::open(a).value();
  }
  void send(const ml::Message& m) { (void)link_->send(ml::encode(m, {1, 191}, seq_++).value()); }
  void listen(int ms) {
    std::vector<ml::Frame> frames;
    (void)link_->poll(parser_, frames, ms);
    for (const auto& f : frames) {
      const auto m = ml::decode(f);
      if (!m) continue;
      if (const auto* h = std::get_if<ml::Heartbeat>(&*m)) heard.heartbeat = *h;
      if (const auto* p = std::get_if<ml::LocalPositionNed>(&*m)) heard.position = *p;
      if (const auto* a = std::get_if<ml::CommandAck>(&*m)) heard.acks.push_back(*a);
      if (const auto* s = std::get_if<ml::StatusText>(&*m))
        heard.texts.emplace_back(s->text.data());
    }
  }
  // Sends a command and waits up to `wait_s` for its answer.
  std::optional<uint8_t> command(ml::MavCmd c, float p1, float p2 = 0, float p3 = 0) {
    ml::CommandLong m;
    m.target_system = 1;
    m.target_component = 1;
    m.command = static_cast<uint16_t>(c);
    m.param1 = p1, m.param2 = p2, m.param3 = p3;
    heard.acks.clear();
    send(m);
    for (int i = 0; i < 50 && heard.acks.empty(); ++i) listen(10);
    if (heard.acks.empty()) return std::nullopt;
    return heard.acks.back().result;
  }
  Heard heard;

 private:
  std::unique_ptr<ml::UdpTransport> link_;
  ml::Parser parser_;
  uint8_t seq_ = 0;
};

bool armed(const Heard& h) {
  return h.heartbeat && (h.heartbeat->base_mode & ml::kModeFlagSafetyArmed) != 0;
}
std::optional<ml::FlightMode> mode(const Heard& h) {
  return h.heartbeat ? ml::flight_mode_of(ml::Autopilot::kPx4, h.heartbeat->custom_mode)
                     : std::nullopt;
}

}  // namespace

TEST(AutopilotSitl, ACompanionFliesOffboardAndItsSilenceLandsThePadWithTheFailsafe) {
  const std::string dir = std::string(AERIE_SOURCE_DIR) + "/config/";
  auto scenario = aerie::sim::load_scenario(dir + "scenarios/default.yaml", {"wind.mean_kmh=5"});
  ASSERT_TRUE(scenario.ok()) << scenario.error().message;
  auto vehicle = rt::load_vehicle_config(scenario->vehicle_path);
  ASSERT_TRUE(vehicle.ok()) << vehicle.error().message;

  std::atomic<uint16_t> port{0};
  std::atomic<bool> stop{false};
  rt::AutopilotSitlOptions o;
  o.address.kind = ml::LinkAddress::Kind::kUdpIn;
  o.address.host = "127.0.0.1";
  o.address.port = 0;  // the system's choice, told back
  o.duration_s = 120.0;
  o.realtime = 1.0;
  o.on_listening = [&](uint16_t p) { port = p; };
  o.stop_requested = [&] { return stop.load(); };
  std::optional<aerie::Result<rt::AutopilotSitlReport>> result;
  std::thread autopilot([&] { result = rt::run_autopilot_sitl(*vehicle, *scenario, o); });
  // However the test ends, the autopilot stops and its thread is joined.
  struct StopAndJoin {
    std::atomic<bool>& stop;
    std::thread& thread;
    ~StopAndJoin() {
      stop = true;
      if (thread.joinable()) thread.join();
    }
  } stop_and_join{stop, autopilot};
  const auto wall_start = Clock::now();
  auto wall_s = [&] { return std::chrono::duration<double>(Clock::now() - wall_start).count(); };
  while (port == 0 && wall_s() < 60.0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_NE(port.load(), 0) << "the autopilot never listened";

  Companion c(port);
  aerie::autopilot::CameraChannelReader camera("127.0.0.1", port);
  for (double beat = 0.0; !c.heard.position && wall_s() < 60.0;) {
    if (wall_s() >= beat) c.send(ml::Heartbeat{}), beat = wall_s() + 1.0;
    c.listen(10);
  }
  ASSERT_TRUE(c.heard.position) << "LOCAL_POSITION_NED streams to whoever sent a HEARTBEAT";
  const uint32_t offboard = ml::custom_mode(ml::Autopilot::kPx4, ml::FlightMode::kOffboard);
  const float main_mode = static_cast<float>((offboard >> 16) & 0xFF);
  EXPECT_EQ(c.command(ml::MavCmd::kDoSetMode, ml::kModeFlagCustomModeEnabled, main_mode),
            static_cast<uint8_t>(ml::MavResult::kDenied))
      << "OFFBOARD before any setpoint";

  // The setpoint: 2 m above where the vehicle rests (NED: z down).
  const ml::LocalPositionNed rest = *c.heard.position;
  aerie::msgs::TrajectoryPoint up;
  up.p_WB = Eigen::Vector3d(rest.y, rest.x, -rest.z + 2.0);
  up.yaw = 0.0;
  std::atomic<bool> streaming{true};
  // The companion's clock is the autopilot's (its time_boot_ms), whatever
  // the pace the machine keeps; heartbeats and setpoints go out by the wall.
  auto since = [&] { return c.heard.position->time_boot_ms * 1e-3; };
  double next_setpoint = 0.0, next_beat = 0.0;
  size_t frames = 0;
  int frame_width = 0;
  auto run_for = [&](double until_s) {
    while (since() < until_s && wall_s() < 240.0) {
      if (wall_s() >= next_beat) c.send(ml::Heartbeat{}), next_beat = wall_s() + 1.0;
      if (streaming && wall_s() >= next_setpoint) {
        c.send(ml::setpoint_of(up, c.heard.position->time_boot_ms, {1, 1}));
        next_setpoint = wall_s() + 0.05;
      }
      c.listen(5);
      for (const auto& f : camera.take(0)) ++frames, frame_width = f.image.width_px;
    }
  };
  const double t0 = since();
  run_for(t0 + 1.5);
  EXPECT_EQ(c.command(ml::MavCmd::kDoSetMode, ml::kModeFlagCustomModeEnabled, main_mode),
            static_cast<uint8_t>(ml::MavResult::kAccepted));
  // Arming is refused until the fixture's estimator has initialised on the pad.
  std::optional<uint8_t> arm;
  for (double until = since() + 1.0; since() < t0 + 40.0 && wall_s() < 240.0; until += 1.0) {
    arm = c.command(ml::MavCmd::kComponentArmDisarm, 1);
    if (arm == static_cast<uint8_t>(ml::MavResult::kAccepted)) break;
    run_for(until);
  }
  ASSERT_EQ(arm, static_cast<uint8_t>(ml::MavResult::kAccepted)) << "never armed";
  double climbed_at = 0.0;
  while (since() < t0 + 60.0 && climbed_at == 0.0 && wall_s() < 240.0) {
    run_for(since() + 0.2);
    if (c.heard.position && rest.z - c.heard.position->z > 1.8) climbed_at = since();
  }
  ASSERT_GT(climbed_at, 0.0) << "the vehicle never climbed to the setpoint";
  EXPECT_TRUE(armed(c.heard));
  EXPECT_EQ(mode(c.heard), ml::FlightMode::kOffboard);
  run_for(since() + 2.0);
  EXPECT_GE(frames, 5u) << "about 7 camera frames a second on the sitl:// channel";
  EXPECT_EQ(frame_width, vehicle->camera.model.width());

  // Silence: the failsafe (LAND) after 1 s, then down on the pad and disarmed.
  streaming = false;
  const double silent_at = since();
  while (since() < silent_at + 30.0 && (armed(c.heard) || !c.heard.heartbeat) && wall_s() < 240.0)
    run_for(since() + 0.2);
  EXPECT_FALSE(armed(c.heard)) << "landed and disarmed within 30 s of the silence";
  EXPECT_EQ(mode(c.heard), ml::FlightMode::kLand);
  bool told = false;
  for (const auto& s : c.heard.texts)
    told = told || s.find("offboard lost: failsafe AUTO.LAND") == 0;
  EXPECT_TRUE(told) << "the failsafe is announced in a STATUSTEXT";

  stop = true;
  autopilot.join();
  ASSERT_TRUE(result && result->ok()) << (result ? result->error().message : "no result");
  const rt::AutopilotSitlReport& r = result->value();
  EXPECT_FALSE(r.crash_reason) << *r.crash_reason;
  EXPECT_EQ(r.liftoffs, 1);
  EXPECT_EQ(r.touchdowns_on_pad, 1) << "straight down where it hovered: on the pad";
  EXPECT_LE(r.sim_s, r.wall_s * o.realtime + 0.05) << "never ahead of its real-time pace";
  EXPECT_EQ(r.parser.bad_checksum, 0u);
}
