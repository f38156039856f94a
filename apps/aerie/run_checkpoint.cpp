#include "run_checkpoint.hpp"

#include <nlohmann/json.hpp>

#include "aerie/autonomy/storage.hpp"
#include "cli_support.hpp"

namespace aerie::cli {

namespace {

using nlohmann::json;

constexpr int kFormat = 1;  // the note's layout; a different one is refused

json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// Reads the note's keys, naming the checkpoint file and the key in an error.
class NoteReader {
 public:
  NoteReader(const json& j, std::string file) : j_(j), file_(std::move(file)) {}

  template <typename T>
  T get(const char* key) const {
    if (!j_.contains(key)) fail(key, "is missing");
    try {
      return j_.at(key).get<T>();
    } catch (const json::exception&) {
      fail(key, "has the wrong type");
    }
  }
  Eigen::VectorXd numbers(const char* key, Eigen::Index n) const {
    const auto v = get<std::vector<double>>(key);
    if (static_cast<Eigen::Index>(v.size()) != n)
      fail(key, "should hold " + std::to_string(n) + " numbers");
    return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw CommandError(file_ + ": checkpoint key '" + key + "' " + what +
                       " (written by another version of aerie?)");
  }

 private:
  const json& j_;
  std::string file_;
};

}  // namespace

std::string checkpoint_note(const ResumePoint& p) {
  const runtime::RunCheckpoint& c = p.checkpoint;
  json touchdowns = json::array();
  for (const auto& d : c.touchdowns_P) touchdowns.push_back({d.x(), d.y()});
  const json j = {{"format", kFormat},
                  {"scenario", p.scenario_path},
                  {"overrides", p.overrides},
                  {"duration_s", p.duration_s},
                  {"max_flights", p.max_flights},
                  {"t_ns", c.t.ns()},
                  {"soc", c.soc},
                  {"p_WB", vec(c.p_WB)},
                  {"q_WB_wxyz", {c.q_WB.w(), c.q_WB.x(), c.q_WB.y(), c.q_WB.z()}},
                  {"wind_direction_rad", c.wind_direction_rad},
                  {"last_flight", c.last_flight},
                  {"landed_on_pad", c.tally.landed_on_pad},
                  {"landed_off_pad", c.tally.landed_off_pad},
                  {"emergency_landings", c.tally.emergency_landings},
                  {"crashes", c.tally.crashes},
                  {"searches", c.tally.searches},
                  {"touchdowns_P", touchdowns},
                  {"time_in_state_s", c.time_in_state_s},
                  {"charge_failures", c.charge_failures},
                  {"aborted_approaches", c.aborted_approaches},
                  {"csv_bytes",
                   {{"events", p.sizes.events},
                    {"flights", p.sizes.flights},
                    {"resources", p.sizes.resources},
                    {"battery", p.sizes.battery}}}};
  return j.dump();
}

ResumePoint read_checkpoint(const std::filesystem::path& path) {
  auto note = autonomy::Storage::snapshot_note(path.string());
  if (!note) throw CommandError(note.error().message);
  const json j = json::parse(*note, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw CommandError(path.string() + ": the checkpoint note is not a JSON object");
  const NoteReader r(j, path.string());
  if (r.get<int>("format") != kFormat) r.fail("format", "is not " + std::to_string(kFormat));
  ResumePoint p;
  p.scenario_path = r.get<std::string>("scenario");
  p.overrides = r.get<std::vector<std::string>>("overrides");
  p.duration_s = r.get<double>("duration_s");
  p.max_flights = r.get<int>("max_flights");
  if (!(p.duration_s > 0.0)) r.fail("duration_s", "is not a positive duration");
  if (p.max_flights < 0) r.fail("max_flights", "is negative");
  runtime::RunCheckpoint& c = p.checkpoint;
  c.t = Timestamp::from_ns(r.get<int64_t>("t_ns"));
  if (c.t.ns() < 0) r.fail("t_ns", "is negative");
  c.soc = r.get<double>("soc");
  if (!(c.soc >= 0.0 && c.soc <= 1.0)) r.fail("soc", "is not within [0, 1]");
  c.p_WB = r.numbers("p_WB", 3);
  const Eigen::VectorXd q = r.numbers("q_WB_wxyz", 4);
  c.q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  if (!std::isfinite(c.p_WB.sum()) || !(std::abs(c.q_WB.norm() - 1.0) < 1e-6))
    r.fail("q_WB_wxyz", "or 'p_WB' is not a pose");
  c.q_WB.normalize();
  c.wind_direction_rad = r.get<double>("wind_direction_rad");
  c.last_flight = r.get<int>("last_flight");
  c.tally.landed_on_pad = r.get<int>("landed_on_pad");
  c.tally.landed_off_pad = r.get<int>("landed_off_pad");
  c.tally.emergency_landings = r.get<int>("emergency_landings");
  c.tally.crashes = r.get<int>("crashes");
  c.tally.searches = r.get<int>("searches");
  for (const auto& d : r.get<std::vector<std::array<double, 2>>>("touchdowns_P"))
    c.touchdowns_P.emplace_back(d[0], d[1]);
  c.time_in_state_s = r.get<std::map<std::string, double>>("time_in_state_s");
  c.charge_failures = r.get<int>("charge_failures");
  c.aborted_approaches = r.get<int>("aborted_approaches");
  const auto bytes = r.get<std::map<std::string, uint64_t>>("csv_bytes");
  auto size_of = [&](const char* name) {
    const auto it = bytes.find(name);
    if (it == bytes.end()) r.fail(std::string("csv_bytes.") + name, "is missing");
    return it->second;
  };
  // battery.csv came later: a checkpoint without it starts the file again.
  const auto battery = bytes.find("battery");
  p.sizes = {size_of("events"), size_of("flights"), size_of("resources"),
             battery == bytes.end() ? 0 : battery->second};
  return p;
}

}  // namespace aerie::cli
