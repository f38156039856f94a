#include "aerie/campaign/campaign_file.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "aerie/core/duration_text.hpp"
#include "aerie/core/params.hpp"
#include "aerie/core/text.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

bool is_file_key(std::string_view key) {
  return std::find(sim::kScenarioFileKeys.begin(), sim::kScenarioFileKeys.end(), key) !=
         sim::kScenarioFileKeys.end();
}

// A value of the campaign file for `key`: a path against the file's folder.
Setting file_setting(const std::string& key, const std::string& value, const fs::path& base) {
  std::string argument = value;
  if (is_file_key(key) && !fs::path(value).is_absolute()) {
    argument = (base / value).lexically_normal().string();
  }
  return Setting{key, value, argument};
}

std::optional<uint64_t> parse_u64(std::string_view t) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

Campaign read_campaign(const params::Reader& r, const std::string& path) {
  const fs::path base = fs::path(path).parent_path();
  Campaign c;
  c.path = path;
  c.name = r.text_or("name", fs::path(path).stem().string());
  const std::string scenario = r.text("scenario");
  c.scenario_path =
      fs::path(scenario).is_absolute() ? scenario : (base / scenario).lexically_normal().string();
  auto seeds = parse_seed_range(r.text("seeds"));
  if (!seeds) r.fail("seeds", seeds.error().message);
  c.seeds = *seeds;
  c.flights = static_cast<int>(r.integer_or("flights", 0, params::Bounds::closed(1, 1e6)));
  if (auto d = r.optional_text("duration")) {
    if (auto parsed = parse_duration(*d); !parsed) r.fail("duration", parsed.error().message);
    c.duration = *d;
  }
  const std::string record = r.text_or("record", "none");
  if (auto mode = parse_record_runs(record)) {
    c.record = *mode;
  } else {
    r.fail("record", "expected none, all or failed, got '" + printable(record) + "'");
  }
  if (auto set = r.optional_section("set")) {
    for (const auto& key : set->keys()) c.set.push_back(file_setting(key, set->text(key), base));
    set->finish();
  }
  if (auto sweep = r.optional_section("sweep")) {
    for (const auto& key : sweep->keys()) {
      SweepAxis axis{key, {}};
      for (const auto& v : sweep->scalar_list(key, 1)) {
        axis.values.push_back(file_setting(key, v, base));
      }
      c.sweep.push_back(std::move(axis));
    }
    sweep->finish();
  }
  r.finish();
  if (c.cell_count() > kMaxCells) {
    r.fail("sweep", "expected at most " + std::to_string(kMaxCells) + " cells, got " +
                        std::to_string(c.cell_count()));
  }
  return c;
}

// The first problem with the size of `c`, or "".
std::string too_large(const Campaign& c) {
  const uint64_t cells = c.cell_count();
  // last - first, not count(): 0:2^64-1 would wrap count() to 0.
  if (c.seeds.last - c.seeds.first >= kMaxRuns || cells * c.seeds.count() > kMaxRuns) {
    return "expected at most " + std::to_string(kMaxRuns) + " runs (cells times seeds), got " +
           std::to_string(cells) + " x " + std::to_string(c.seeds.count());
  }
  return "";
}

}  // namespace

size_t Campaign::cell_count() const {
  size_t n = 1;
  for (const auto& a : sweep) {
    n *= a.values.size();
    if (n > kMaxCells) return kMaxCells + 1;
  }
  return n;
}

Result<SeedRange> parse_seed_range(std::string_view text) {
  const auto colon = text.find(':');
  const auto first = parse_u64(text.substr(0, colon));
  const auto last = colon == std::string_view::npos ? first : parse_u64(text.substr(colon + 1));
  if (!first || !last || *first > *last) {
    return Error{"expected seeds A:B with A <= B (or one seed A), got '" + printable(text) + "'"};
  }
  return SeedRange{*first, *last};
}

Result<Campaign> load_campaign(const std::string& path) {
  auto c = params::load<Campaign>(path, [&](params::Reader& r) { return read_campaign(r, path); });
  if (!c) return c;
  if (const auto why = too_large(*c); !why.empty()) return Error{path + ": seeds: " + why};
  return c;
}

Result<Campaign> apply_overrides(Campaign c, const CampaignOverrides& o) {
  if (o.seeds) {
    auto s = parse_seed_range(*o.seeds);
    if (!s) return Error{"--seeds: " + s.error().message};
    c.seeds = *s;
  }
  if (o.flights) {
    if (*o.flights < 1) return Error{"--flights: expected a number of flights >= 1"};
    c.flights = *o.flights;
  }
  if (o.duration) {
    if (auto d = parse_duration(*o.duration); !d) return Error{"--duration: " + d.error().message};
    c.duration = *o.duration;
  }
  for (const auto& a : o.set) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      return Error{"--set " + printable(a) + ": expected KEY=VALUE with a dotted KEY"};
    }
    // As `aerie sim --set` takes it: a path relative to the working directory.
    const Setting s{a.substr(0, eq), a.substr(eq + 1), a.substr(eq + 1)};
    std::erase_if(c.sweep, [&](const SweepAxis& axis) { return axis.key == s.key; });
    std::erase_if(c.set, [&](const Setting& x) { return x.key == s.key; });
    c.set.push_back(s);
  }
  if (o.record) {
    const auto mode = parse_record_runs(*o.record);
    if (!mode)
      return Error{"--record: expected none, all or failed, got '" + printable(*o.record) + "'"};
    c.record = *mode;
  }
  if (const auto why = too_large(c); !why.empty()) return Error{"--seeds: " + why};
  return c;
}

const char* to_string(RecordRuns r) {
  switch (r) {
    case RecordRuns::kNone:
      return "none";
    case RecordRuns::kAll:
      return "all";
    case RecordRuns::kFailed:
      return "failed";
  }
  return "none";
}

std::optional<RecordRuns> parse_record_runs(std::string_view text) {
  for (const RecordRuns r : {RecordRuns::kNone, RecordRuns::kAll, RecordRuns::kFailed})
    if (text == to_string(r)) return r;
  return std::nullopt;
}

}  // namespace aerie::campaign
