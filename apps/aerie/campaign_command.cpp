#include "campaign_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "aerie/campaign/campaign_dir.hpp"
#include "aerie/campaign/flight_table.hpp"
#include "aerie/campaign/local_backend.hpp"
#include "aerie/campaign/slurm_backend.hpp"
#include "aerie/campaign/statistics.hpp"
#include "aerie/core/duration_text.hpp"
#include "aerie/core/params.hpp"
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
  std::string partition, time;
  int resubmits = 2;
  std::string record;
};

// What the campaign has done so far, for its progress line.
struct Progress {
  size_t runs = 0, done = 0, kept = 0, failed = 0;
  int landings = 0, on_pad = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  bool tty = false;
  bool quiet = true;  // while the runs kept from before are counted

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
  // The terminal's one line, rewritten in place.
  void line() const {
    std::fprintf(stderr, "\r\033[Kcampaign: %zu/%zu runs, %d landings (%d on the pad)%s%s", done,
                 runs, landings, on_pad,
                 failed > 0 ? (", " + std::to_string(failed) + " failed").c_str() : "",
                 eta().c_str());
  }
  void show(const RunSpec& r, int exit_code, double wall_s) const {
    if (quiet) return;
    if (tty) {
      line();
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
    if (r.record != campaign::RecordRuns::kNone)
      j.argv.insert(j.argv.end(), {"--record", dir.recording_path(r).string()});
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

// The results so far: each run's files once it has ended for good.
struct Tally {
  campaign::PlanResults results;
  std::vector<int> exit_of;  // -1: not ended
  Progress progress;
  std::string error;  // a finished run whose files could not be read or recorded

  void ended(const campaign::CampaignDir& dir, const Plan& plan, size_t i, int exit_code,
             double wall_s) {
    if (exit_code == 0 || exit_code == 2) {
      auto r = campaign::read_run(dir.run_dir(plan.runs[i]));
      if (!r) {
        error = r.error().message + " (a finished run's files are damaged)";
        return;
      }
      results[i] = std::move(*r);
    }
    exit_of[i] = exit_code;
    ++progress.done;
    progress.failed += exit_code != 0 ? 1 : 0;
    progress.count(results[i]);
    progress.show(plan.runs[i], exit_code, wall_s);
  }
};

void run_local(const campaign::CampaignDir& dir, const Plan& plan,
               const std::vector<size_t>& pending, int jobs, Tally& tally) {
  const campaign::LocalBackend backend(fs::read_symlink("/proc/self/exe").string(), jobs);
  const auto status = backend.run(
      jobs_of(dir, plan, pending),
      [&](const campaign::JobEnd& e) {
        const size_t i = pending[e.index];
        if (!campaign::is_final_exit(e.exit_code)) return;  // stopped: run again next time
        dir.settle_recording(plan.runs[i], e.exit_code);
        if (auto st = dir.record(plan.runs[i], {e.exit_code, e.wall_s}); !st) {
          tally.error = st.error().message;
          return;
        }
        tally.ended(dir, plan, i, e.exit_code, e.wall_s);
      },
      [] { return stop_signal() != 0; });
  if (!status) throw CommandError(status.error().message);
}

// The runs that never got a record from Slurm, or "".
std::string run_slurm(const campaign::CampaignDir& dir, const Plan& plan,
                      const std::vector<size_t>& pending, const campaign::SlurmOptions& so,
                      Tally& tally) {
  const campaign::SlurmBackend backend(fs::read_symlink("/proc/self/exe").string(), so);
  const auto status = backend.run(
      dir, plan, pending,
      [&](size_t i, const campaign::RunRecord& rec) {
        tally.ended(dir, plan, i, rec.exit_code, rec.wall_s);
      },
      [&](const std::string& line) {
        std::fprintf(stderr, "%scampaign: %s\n", tally.progress.tty ? "\r\033[K" : "",
                     line.c_str());
      },
      [] { return stop_signal() != 0; });
  if (!status) throw CommandError("--backend slurm: " + status.error().message);
  size_t missing = 0;
  for (const size_t i : pending) missing += tally.exit_of[i] < 0 ? 1 : 0;
  if (missing == 0 || stop_signal() != 0) return "";
  return std::to_string(missing) + " runs never finished on Slurm in " +
         std::to_string(so.resubmits + 1) +
         " submissions (the tasks' output: " + (dir.path() / "slurm").string() + ")";
}

// flights.csv and campaign.json, then the exit status: stopped, failed runs, or 0.
void write_results(const campaign::Campaign& c, const Plan& plan, const campaign::CampaignDir& dir,
                   const Tally& tally, const std::string& out, const std::string& unfinished) {
  std::vector<std::string> failed;
  std::string why;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (tally.exit_of[i] <= 0) continue;
    failed.push_back(plan.runs[i].id);
    if (failed.size() <= 3) {
      why += (why.empty() ? "" : "; ") + plan.runs[i].id + " exited " +
             std::to_string(tally.exit_of[i]) + ": " + dir.last_error_line(plan.runs[i]);
    }
  }
  auto merged = campaign::merged_flights_csv(c, plan, tally.results);
  if (!merged) throw CommandError(merged.error().message);
  write_file_atomically((dir.path() / "flights.csv").string(), *merged);
  // The same table for SQL: read back from the text just written (none
  // before the first run has finished).
  if (!merged->empty()) {
    auto table = campaign::parse_csv(*merged, (dir.path() / "flights.csv").string());
    if (!table) throw CommandError(table.error().message);
    if (auto st = campaign::write_flights_sqlite(dir.path() / "flights.sqlite", *table); !st)
      throw CommandError(st.error().message);
  }
  const auto summary = campaign::campaign_json(c, plan, tally.results, failed);
  write_file_atomically((dir.path() / "campaign.json").string(), summary.dump(2) + "\n");

  std::printf("%s: %zu of %zu runs finished\n", c.name.c_str(), tally.progress.done,
              plan.runs.size());
  print_cells(plan, summary);
  std::printf("  written to %s (flights.csv, flights.sqlite, campaign.json, runs/)\n", out.c_str());
  if (!tally.error.empty()) throw CommandError(tally.error);
  if (stop_signal() != 0) {
    std::fprintf(stderr, "aerie: campaign stopped by %s; run the same command to resume it\n",
                 stop_signal_name());
    throw ExitRequest(128 + stop_signal());
  }
  if (!unfinished.empty()) throw RunFailed(unfinished);
  if (!failed.empty()) {
    throw RunFailed(std::to_string(failed.size()) + " of " + std::to_string(plan.runs.size()) +
                    " runs failed (" + why + (failed.size() > 3 ? "; ..." : "") + ")");
  }
}

campaign::Campaign load(CampaignOptions& o) {
  if (!o.seeds.empty()) o.overrides.seeds = o.seeds;
  if (!o.duration.empty()) o.overrides.duration = o.duration;
  if (o.flights != 0) o.overrides.flights = o.flights;
  if (!o.record.empty()) o.overrides.record = o.record;
  if (o.jobs < 0) throw CommandError("--jobs: expected a number of processes >= 1");
  if (o.backend != "slurm" && (!o.partition.empty() || !o.time.empty()))
    throw CommandError("--partition and --time are for --backend slurm");
  auto loaded = campaign::load_campaign(o.file);
  if (!loaded) throw CommandError(loaded.error().message);
  auto c = campaign::apply_overrides(*loaded, o.overrides);
  if (!c) throw CommandError(c.error().message);
  return *c;
}

void run_campaign(CampaignOptions o) {
  const campaign::Campaign c = load(o);
  const Plan plan = campaign::make_plan(c);
  if (auto st = campaign::check_cells(c, plan); !st) throw CommandError(st.error().message);
  auto dir = campaign::CampaignDir::open(o.out);
  if (!dir) throw CommandError(dir.error().message);
  if (auto st = dir->write_plan(c, plan); !st) throw CommandError(st.error().message);

  Tally tally{
      campaign::PlanResults(plan.runs.size()), std::vector<int>(plan.runs.size(), -1), {}, {}};
  std::vector<size_t> pending;
  size_t stale = 0;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (const auto rec = dir->finished(plan.runs[i])) {
      tally.ended(*dir, plan, i, rec->exit_code, rec->wall_s);
    } else {
      stale += dir->stale(plan.runs[i]) ? 1 : 0;
      pending.push_back(i);
    }
  }
  if (!tally.error.empty()) throw CommandError(tally.error);
  tally.progress.runs = plan.runs.size();
  tally.progress.kept = tally.progress.done;
  tally.progress.start = std::chrono::steady_clock::now();
  tally.progress.tty = isatty(STDERR_FILENO) != 0;
  const int jobs = o.jobs > 0 ? o.jobs : campaign::available_cores();
  std::fprintf(
      stderr,
      "campaign %s: %zu runs (%zu cells x %llu seeds); %zu finished and kept%s; "
      "%zu to run%s\n",
      c.name.c_str(), plan.runs.size(), plan.cells.size(),
      static_cast<unsigned long long>(c.seeds.count()), tally.progress.kept,
      stale > 0 ? (", " + std::to_string(stale) + " run again (their arguments changed)").c_str()
                : "",
      pending.size(),
      o.backend == "slurm" ? " on Slurm" : (", " + std::to_string(jobs) + " at a time").c_str());
  tally.progress.quiet = false;
  if (tally.progress.tty) tally.progress.line();
  const StopSignals signals;
  std::string unfinished;
  if (o.backend == "slurm") {
    campaign::SlurmOptions so;
    so.job_name = c.name;
    so.partition = o.partition;
    so.time = o.time;
    so.resubmits = o.resubmits;
    unfinished = run_slurm(*dir, plan, pending, so, tally);
  } else {
    run_local(*dir, plan, pending, jobs, tally);
  }
  if (tally.progress.tty) std::fprintf(stderr, "\n");
  write_results(c, plan, *dir, tally, o.out, unfinished);
}

struct TaskOptions {
  std::string out, list;
  int64_t index = -1;
};

// The run named on line `index` of `list` (from 0), as one Slurm array task
// runs it: an `aerie sim` child, its record written once it has ended for good.
void run_task(const TaskOptions& o) {
  auto dir = campaign::CampaignDir::open(o.out);
  if (!dir) throw CommandError(dir.error().message);
  std::string text;
  try {
    text = params::Reader::read_text_file(o.list, "a campaign's list of runs", size_t{64} << 20);
  } catch (const params::ConfigError& e) {
    throw CommandError(e.what());
  }
  std::istringstream lines(text);
  std::string id;
  std::string line;
  for (int64_t k = 0; std::getline(lines, line); ++k) {
    if (k == o.index) {
      id = line;
      break;
    }
  }
  if (o.index < 0 || id.empty()) {
    throw CommandError(o.list + ": no run on line " + std::to_string(o.index) + " (from 0)");
  }
  auto spec = dir->planned(id);
  if (!spec) throw CommandError(spec.error().message);
  if (dir->finished(*spec)) {
    std::fprintf(stderr, "campaign-task: %s has finished already\n", id.c_str());
    return;
  }
  const StopSignals signals;
  const campaign::LocalBackend backend(fs::read_symlink("/proc/self/exe").string(), 1);
  int exit_code = -1;
  std::string record_error;
  const auto status = backend.run(
      jobs_of(*dir, Plan{{}, {*spec}}, {0}),
      [&](const campaign::JobEnd& e) {
        exit_code = e.exit_code;
        if (!campaign::is_final_exit(e.exit_code)) return;
        dir->settle_recording(*spec, e.exit_code);
        if (auto st = dir->record(*spec, {e.exit_code, e.wall_s}); !st)
          record_error = st.error().message;
      },
      [] { return stop_signal() != 0; });
  if (!status) throw CommandError(status.error().message);
  if (!record_error.empty()) throw CommandError(record_error);
  if (exit_code < 0) throw ExitRequest(128 + stop_signal());  // stopped before the run began
  std::fprintf(stderr, "campaign-task: %s exited %d\n", id.c_str(), exit_code);
  if (exit_code != 0) throw ExitRequest(exit_code);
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
  s->add_option("--record", o->record,
                "Keep each run's recording as runs/<id>/run.mcap: none, all, or failed (only the "
                "runs whose aerie sim did not exit 0), in place of the file's `record`");
  s->add_option("--jobs", o->jobs, "Runs at once (default: the number of cores)");
  s->add_option("--backend", o->backend,
                "Where the runs go: local (this machine's processes) or slurm (job arrays "
                "through sbatch; DIR on a file system the nodes share)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  s->add_option("--partition", o->partition, "With --backend slurm: sbatch --partition");
  s->add_option("--time", o->time,
                "With --backend slurm: sbatch --time for each run, e.g. 2:00:00");
  s->add_option("--resubmits", o->resubmits,
                "With --backend slurm: how often the runs of failed tasks are submitted again")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  s->callback([o] { run_campaign(*o); });

  auto t = std::make_shared<TaskOptions>();
  CLI::App* task = app.add_subcommand(
      "campaign-task", "Fly one run of a campaign (what each Slurm array task runs)");
  task->add_option("--out", t->out, "The campaign's directory")->required();
  task->add_option("--list", t->list, "The file of run ids, one a line")->required();
  task->add_option("--index", t->index, "The line of the run to fly, from 0 ($SLURM_ARRAY_TASK_ID)")
      ->required();
  task->callback([t] { run_task(*t); });
}

}  // namespace aerie::cli
