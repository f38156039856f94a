#include "aerie/campaign/plan.hpp"

#include "aerie/sim/scenario.hpp"

namespace aerie::campaign {
namespace {

std::vector<Cell> crossed_cells(const Campaign& c) {
  std::vector<Cell> cells{Cell{}};
  for (const auto& axis : c.sweep) {
    std::vector<Cell> next;
    next.reserve(cells.size() * axis.values.size());
    for (const auto& cell : cells) {
      for (const auto& v : axis.values) {
        Cell n = cell;
        n.values.push_back(v);
        next.push_back(std::move(n));
      }
    }
    cells = std::move(next);
  }
  for (size_t i = 0; i < cells.size(); ++i) cells[i].index = i;
  return cells;
}

std::vector<std::string> overrides_of(const Campaign& c, const Cell& cell) {
  std::vector<std::string> out;
  for (const auto& s : c.set) out.push_back(s.key + "=" + s.argument);
  for (const auto& s : cell.values) out.push_back(s.key + "=" + s.argument);
  return out;
}

std::string describe(const Cell& cell) {
  std::string text;
  for (const auto& v : cell.values) text += (text.empty() ? "" : ", ") + v.key + "=" + v.value;
  return text;
}

}  // namespace

Plan make_plan(const Campaign& c) {
  Plan p;
  p.cells = crossed_cells(c);
  p.runs.reserve(p.cells.size() * c.seeds.count());
  for (uint64_t seed = c.seeds.first;; ++seed) {
    for (const auto& cell : p.cells) {
      RunSpec r;
      r.id = "c";  // appended piece by piece: GCC 12 misreads "c" + a + "-s" (-Wrestrict)
      r.id.append(std::to_string(cell.index)).append("-s").append(std::to_string(seed));
      r.cell = cell.index;
      r.seed = seed;
      r.sim_args = {"sim", c.scenario_path, "--seed", std::to_string(seed)};
      for (const auto& o : overrides_of(c, cell)) {
        r.sim_args.push_back("--set");
        r.sim_args.push_back(o);
      }
      if (c.flights > 0) {
        r.sim_args.push_back("--flights");
        r.sim_args.push_back(std::to_string(c.flights));
      }
      if (c.duration) {
        r.sim_args.push_back("--duration");
        r.sim_args.push_back(*c.duration);
      }
      r.sim_args.push_back("--json");
      r.record = c.record;
      p.runs.push_back(std::move(r));
    }
    if (seed == c.seeds.last) break;  // also when last is the largest uint64
  }
  return p;
}

Status check_cells(const Campaign& c, const Plan& plan) {
  for (const auto& cell : plan.cells) {
    auto overrides = overrides_of(c, cell);
    overrides.push_back("seed=" + std::to_string(c.seeds.first));
    auto s = sim::load_scenario(c.scenario_path, overrides);
    if (!s) {
      const std::string where = cell.values.empty() ? "" : "sweep cell " + describe(cell) + ": ";
      return Error{c.path + ": " + where + s.error().message};
    }
    if (!c.duration && !s->duration) {
      return Error{c.path + ": the scenario " + c.scenario_path +
                   " has no duration; give the campaign a duration"};
    }
  }
  return {};
}

}  // namespace aerie::campaign
