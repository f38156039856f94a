#include "campaign_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "aerie/campaign/campaign_dir.hpp"
#include "aerie/campaign/local_backend.hpp"
#include "aerie/campaign/statistics.hpp"
#include "aerie/core/duration_text.hpp"
#include "cli_support.hpp"
#include "stop_signals.hpp"

namespace aerie::cli {
namespace {

namespace fs = std::filesystem;
using campaign::Plan;
using campaign::RunSpec;

struct CampaignOptions {
  std::string file;
  std::string out;
  campaign::CampaignOverrides overrides;
  std::string seeds, duration;
  int flights = 0;
  int jobs = 0;
  std::string backend = "local";
};

// What the campaign has done so far, for its progress line.
struct Progress {
  size_t runs = 0, done = 0, kept = 0, failed = 0;
  int landings = 0, on_pad = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  bool tty = false;

  void count(const std::optional<campaign::RunResult>& r) {
    if (!r) return;
    const int outcome = r->flights.column("outcome");
    for (const auto& row : r->flights.rows) {
      landings += row[outcome] == "pad" || row[outcome] == "off_pad";
      on_pad += row[outcome] == "pad";
    }
  }
  [[nodiscard]] std::string eta() const {
    const size_t ran = done - kept;
    if (ran == 0 || done >= runs) return "";
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    const double left_s =
        wall.count() / static_cast<double>(ran) * static_cast<double>(runs - done);
    return ", about " + format_duration(Duration::seconds(std::round(left_s))) + " left";
  }
  void show(const RunSpec& r, int exit_code, double wall_s) const {
    if (tty) {
      std::fprintf(stderr, "\r\033[Kcampaign: %zu/%zu runs, %d landings (%d on the pad)%s%s", done,
                   runs, landings, on_pad,
                   failed > 0 ? (", " + std::to_string(failed) + " failed").c_str() : "",
                   eta().c_str());
    } else {
      std::fprintf(stderr, "campaign: [%zu/%zu] %s exited %d after %.1f s; %d landings so far\n",
                   done, runs, r.id.c_str(), exit_code, wall_s, landings);
    }
  }
};

std::vector<campaign::Job> jobs_of(const campaign::CampaignDir& dir, const Plan& plan,
                                   const std::vector<size_t>& pending) {
  std::vector<campaign::Job> jobs;
  for (const size_t i : pending) {
    const RunSpec& r = plan.runs[i];
    campaign::Job j{r.sim_args, dir.stdout_path(r), dir.stderr_path(r)};
    // A run cut short left files; --force replaces them (docs/outputs.md).
    j.argv.insert(j.argv.end(), {"--out", dir.run_dir(r).string(), "--force"});
    jobs.push_back(std::move(j));
  }
  return jobs;
}

// A line per cell: its sweep values as written, its landings and ellipse.
void print_cells(const Plan& plan, const nlohmann::json& j) {
  for (const auto& cell : plan.cells) {
    std::string values;
    for (const auto& v : cell.values)
      values += (values.empty() ? "" : ", ") + v.key + "=" + v.value;
    const auto& s = j["cells"][cell.index];
    std::printf("  %s: %d runs, %d landings, %d on the pad",
                values.empty() ? "all" : values.c_str(), s["runs"].get<int>(),
                s["landings"].get<int>(), s["on_pad"].get<int>());
    if (s["landing_error_2sigma"].is_object()) {
      std::printf(", 2-sigma %.3f x %.3f m", s["landing_error_2sigma"]["major_m"].get<double>(),
                  s["landing_error_2sigma"]["minor_m"].get<double>());
    }
    std::printf(", %d crashes, %d emergency landings\n", s["crashes"].get<int>(),
                s["emergency_landings"].get<int>());
  }
}

void run_campaign(CampaignOptions o) {
  if (o.out.empty()) throw CommandError("--out: give the campaign's directory");
  if (!o.seeds.empty()) o.overrides.seeds = o.seeds;
  if (!o.duration.empty()) o.overrides.duration = o.duration;
  if (o.flights != 0) o.overrides.flights = o.flights;
  if (o.jobs < 0) throw CommandError("--jobs: expected a number of processes >= 1");
  auto loaded = campaign::load_campaign(o.file);
  if (!loaded) throw CommandError(loaded.error().message);
  auto c = campaign::apply_overrides(*loaded, o.overrides);
  if (!c) throw CommandError(c.error().message);
  const Plan plan = campaign::make_plan(*c);
  if (auto st = campaign::check_cells(*c, plan); !st) throw CommandError(st.error().message);
  auto dir = campaign::CampaignDir::open(o.out);
  if (!dir) throw CommandError(dir.error().message);
  if (auto st = dir->write_plan(*c, plan); !st) throw CommandError(st.error().message);

  campaign::PlanResults results(plan.runs.size());
  std::vector<int> exit_of(plan.runs.size(), -1);
  std::vector<size_t> pending;
  size_t stale = 0;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    const auto rec = dir->finished(plan.runs[i]);
    if (!rec) {
      stale += dir->stale(plan.runs[i]) ? 1 : 0;
      pending.push_back(i);
      continue;
    }
    exit_of[i] = rec->exit_code;
    if (rec->exit_code == 0 || rec->exit_code == 2) {
      auto r = campaign::read_run(dir->run_dir(plan.runs[i]));
      if (!r) throw CommandError(r.error().message + " (a finished run's files are damaged)");
      results[i] = std::move(*r);
    }
  }
  const int jobs = o.jobs > 0 ? o.jobs : campaign::available_cores();
  Progress progress;
  progress.runs = plan.runs.size();
  progress.kept = progress.done = plan.runs.size() - pending.size();
  progress.tty = isatty(STDERR_FILENO) != 0;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    progress.count(results[i]);
    progress.failed += exit_of[i] > 0 ? 1 : 0;
  }
  std::fprintf(stderr,
               "campaign %s: %zu runs (%zu cells x %llu seeds); %zu finished and kept%s; "
               "%zu to run, %d at a time\n",
               c->name.c_str(), plan.runs.size(), plan.cells.size(),
               static_cast<unsigned long long>(c->seeds.count()), progress.kept,
               stale > 0
                   ? (", " + std::to_string(stale) + " run again (their arguments changed)").c_str()
                   : "",
               pending.size(), jobs);

  const StopSignals signals;
  const auto jobs_list = jobs_of(*dir, plan, pending);
  const campaign::LocalBackend backend(fs::read_symlink("/proc/self/exe").string(), jobs);
  std::string record_error;
  const auto status = backend.run(
      jobs_list,
      [&](const campaign::JobEnd& e) {
        const size_t i = pending[e.index];
        const RunSpec& r = plan.runs[i];
        if (!campaign::is_final_exit(e.exit_code)) return;  // stopped: run again next time
        if (e.exit_code == 0 || e.exit_code == 2) {
          auto res = campaign::read_run(dir->run_dir(r));
          if (!res) {
            record_error = res.error().message;
            return;
          }
          results[i] = std::move(*res);
        }
        if (auto st = dir->record(r, {e.exit_code, e.wall_s}); !st)
          record_error = st.error().message;
        exit_of[i] = e.exit_code;
        ++progress.done;
        progress.failed += e.exit_code != 0 ? 1 : 0;
        progress.count(results[i]);
        progress.show(r, e.exit_code, e.wall_s);
      },
      [] { return stop_signal() != 0; });
  if (progress.tty) std::fprintf(stderr, "\n");
  if (!status) throw CommandError(status.error().message);

  std::vector<std::string> failed;
  std::string why;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (exit_of[i] <= 0) continue;
    failed.push_back(plan.runs[i].id);
    if (failed.size() <= 3) {
      why += (why.empty() ? "" : "; ") + plan.runs[i].id + " exited " + std::to_string(exit_of[i]) +
             ": " + dir->last_error_line(plan.runs[i]);
    }
  }
  auto merged = campaign::merged_flights_csv(*c, plan, results);
  if (!merged) throw CommandError(merged.error().message);
  write_file_atomically((dir->path() / "flights.csv").string(), *merged);
  const auto summary = campaign::campaign_json(*c, plan, results, failed);
  write_file_atomically((dir->path() / "campaign.json").string(), summary.dump(2) + "\n");

  std::printf("%s: %zu of %zu runs finished\n", c->name.c_str(), progress.done, plan.runs.size());
  print_cells(plan, summary);
  std::printf("  written to %s (flights.csv, campaign.json, runs/)\n", o.out.c_str());
  if (!record_error.empty()) throw CommandError(record_error);
  if (stop_signal() != 0) {
    std::fprintf(stderr, "aerie: campaign stopped by %s; run the same command to resume it\n",
                 stop_signal_name());
    throw ExitRequest(128 + stop_signal());
  }
  if (!failed.empty()) {
    throw RunFailed(std::to_string(failed.size()) + " of " + std::to_string(plan.runs.size()) +
                    " runs failed (" + why + (failed.size() > 3 ? "; ..." : "") + ")");
  }
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* s = app.add_subcommand(
      "campaign", "Run a study: a scenario over many seeds and a sweep of keys, merged");
  s->add_option("CAMPAIGN", o->file, "Campaign YAML (docs/campaigns.md)")->required();
  s->add_option("--out", o->out,
                "The campaign's directory: runs/, flights.csv, campaign.json (a campaign "
                "already there resumes)")
      ->required();
  s->add_option("--seeds", o->seeds, "Seeds A:B, in place of the file's");
  s->add_option("--flights", o->flights, "Flights per run, in place of the file's");
  s->add_option("--duration", o->duration, "Longest run, e.g. 12h, in place of the file's");
  s->add_option("--set", o->overrides.set,
                "Override a scenario key in every run: KEY=VALUE (repeatable; fixes a swept key)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--jobs", o->jobs, "Runs at once (default: the number of cores)");
  s->add_option("--backend", o->backend, "Where the runs go: local (this machine's processes)")
      ->check(CLI::IsMember({"local"}));
  s->callback([o] { run_campaign(*o); });
}

}  // namespace aerie::cli
