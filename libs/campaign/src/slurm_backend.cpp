#include "aerie/campaign/slurm_backend.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "aerie/core/text.hpp"

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

// squeue failing this many times in a row ends the campaign.
constexpr int kMaxSqueueFailures = 5;

// A word for sh: in single quotes, a quote as '\''.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (const char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string job_name(const std::string& campaign) {
  std::string name = "aerie-";
  // Letters, digits and dashes only: the name goes into the script's #SBATCH line.
  for (const char ch : campaign) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
  return name.substr(0, 64);
}

// The first batch number no earlier submission of this campaign used.
int next_batch(const fs::path& slurm_dir) {
  int n = 0;
  while (fs::exists(slurm_dir / ("batch-" + std::to_string(n) + ".sh"))) ++n;
  return n;
}

void cancel(const std::vector<std::string>& jobs) {
  if (jobs.empty()) return;
  std::vector<std::string> argv{"scancel"};
  argv.insert(argv.end(), jobs.begin(), jobs.end());
  (void)run_tool(argv);
}

// The array jobs of `jobs` still queued or running (squeue --me lists only ours).
Result<std::set<std::string>> still_queued(const std::vector<std::string>& jobs) {
  auto out = run_tool({"squeue", "--me", "--noheader", "--format=%F"});
  if (!out) return out.error();
  std::set<std::string> queued;
  std::istringstream lines(*out);
  for (std::string line; std::getline(lines, line);) {
    if (std::find(jobs.begin(), jobs.end(), line) != jobs.end()) queued.insert(line);
  }
  return queued;
}

// Keeps the id of an array this campaign submitted (slurm/jobs.txt).
void remember(const fs::path& slurm_dir, const std::string& id) {
  std::ofstream(slurm_dir / "jobs.txt", std::ios::app) << id << "\n";
}

// The arrays an earlier start of this campaign submitted that are still
// queued or running are cancelled, and waited for: a campaign killed before
// it could cancel them leaves them flying, and no run may be flown by two
// tasks at once.
Status cancel_earlier(const fs::path& slurm_dir, double poll_s,
                      const std::function<void(const std::string&)>& note,
                      const std::function<bool()>& stop) {
  std::vector<std::string> earlier;
  std::ifstream in(slurm_dir / "jobs.txt");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) earlier.push_back(line);
  }
  if (earlier.empty()) return {};
  auto queued = still_queued(earlier);
  if (!queued) return queued.error();
  if (queued->empty()) return {};
  const std::vector<std::string> ids(queued->begin(), queued->end());
  std::string list;
  for (const auto& id : ids) list += (list.empty() ? "" : ", ") + id;
  note("slurm: cancelling the arrays of an earlier start, still queued: " + list);
  cancel(ids);
  while (!stop()) {
    queued = still_queued(ids);
    if (!queued) return queued.error();
    if (queued->empty()) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  return {};
}

}  // namespace

Result<std::string> run_tool(const std::vector<std::string>& argv) {
  int out[2], err[2];
  if (::pipe(out) != 0) return Error{argv[0] + ": pipe: " + std::strerror(errno)};
  if (::pipe(err) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    return Error{argv[0] + ": pipe: " + std::strerror(errno)};
  }
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(err[1], STDERR_FILENO);
    ::close(out[0]);
    ::close(err[0]);
    ::execvp(cargv[0], cargv.data());
    const char msg[] = "not found on PATH\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  if (pid < 0) {
    ::close(out[0]);
    ::close(err[0]);
    return Error{argv[0] + ": fork: " + std::strerror(errno)};
  }
  std::string text[2];
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  int open_fds = 2;
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buf[4096];
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0 && text[i].size() < (size_t{1} << 24)) {
        text[i].append(buf, static_cast<size_t>(n));
      } else if (n == 0 || (n < 0 && errno != EINTR)) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    // Its lines as one sentence: "sbatch: error: ...; sbatch: error: ...".
    std::string why;
    std::istringstream lines(text[1]);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty()) why += (why.empty() ? "" : "; ") + line;
    }
    return Error{argv[0] + " failed" +
                 (WIFEXITED(status) ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")" : "") +
                 ": " + printable(why, 400)};
  }
  return text[0];
}

Result<std::string> SlurmBackend::submit(const CampaignDir& dir, const Plan& plan,
                                         const std::vector<size_t>& runs, int batch) const {
  const fs::path slurm = dir.path() / "slurm";
  const std::string stem = "batch-" + std::to_string(batch);
  std::string list;
  for (const size_t i : runs) list += plan.runs[i].id + "\n";
  if (!(std::ofstream(slurm / (stem + ".txt")) << list)) {
    return Error{(slurm / (stem + ".txt")).string() + ": cannot write it"};
  }
  std::string script = "#!/bin/sh\n";
  script += "#SBATCH --job-name=" + job_name(o_.job_name) + "\n";
  script += "#SBATCH --array=0-" + std::to_string(runs.size() - 1) + "\n";
  script += "#SBATCH --output=" + (slurm / (stem + "_%a.out")).string() + "\n";
  script += "#SBATCH --cpus-per-task=1\n";
  if (!o_.partition.empty()) script += "#SBATCH --partition=" + o_.partition + "\n";
  if (!o_.time.empty()) script += "#SBATCH --time=" + o_.time + "\n";
  script += "exec " + sh_quote(program_) + " campaign-task --out " + sh_quote(dir.path().string()) +
            " --list " + sh_quote((slurm / (stem + ".txt")).string()) +
            " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  const fs::path script_path = slurm / (stem + ".sh");
  if (!(std::ofstream(script_path) << script)) {
    return Error{script_path.string() + ": cannot write it"};
  }
  auto out = run_tool({"sbatch", "--parsable", script_path.string()});
  if (!out) return out.error();
  std::string id = out->substr(0, out->find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    return Error{"sbatch: expected a job id, got '" + printable(*out) + "'"};
  }
  return id;
}

Status SlurmBackend::run(const CampaignDir& dir, const Plan& plan,
                         const std::vector<size_t>& pending,
                         const std::function<void(size_t, const RunRecord&)>& on_record,
                         const std::function<void(const std::string&)>& note,
                         const std::function<bool()>& stop) const {
  std::error_code ec;
  fs::create_directories(dir.path() / "slurm", ec);
  if (ec) return Error{(dir.path() / "slurm").string() + ": cannot create it: " + ec.message()};
  if (auto st = cancel_earlier(dir.path() / "slurm", o_.poll_s, note, stop); !st) return st;
  int batch = next_batch(dir.path() / "slurm");
  std::vector<size_t> todo = pending;
  for (int attempt = 0; attempt <= o_.resubmits && !todo.empty(); ++attempt) {
    std::vector<std::string> jobs;
    for (size_t from = 0; from < todo.size(); from += o_.max_array_tasks) {
      const std::vector<size_t> part(todo.begin() + static_cast<std::ptrdiff_t>(from),
                                     todo.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                        todo.size(), from + o_.max_array_tasks)));
      auto id = submit(dir, plan, part, batch++);
      if (!id) {
        cancel(jobs);
        return id.error();
      }
      jobs.push_back(*id);
      remember(dir.path() / "slurm", *id);
      note("slurm: job array " + *id + " of " + std::to_string(part.size()) + " runs" +
           (attempt > 0 ? " (their tasks failed; submitted again)" : ""));
    }
    std::vector<size_t> waiting = todo;
    int squeue_failures = 0;
    const auto collect = [&] {
      std::erase_if(waiting, [&](size_t i) {
        const auto rec = dir.finished(plan.runs[i]);
        if (rec) on_record(i, *rec);
        return rec.has_value();
      });
    };
    while (true) {
      if (stop()) {
        cancel(jobs);
        return {};
      }
      collect();
      auto queued = still_queued(jobs);
      if (!queued) {
        // A busy controller may time out a query now and then; give up on
        // the campaign only when it keeps failing.
        if (++squeue_failures < kMaxSqueueFailures) {
          std::this_thread::sleep_for(std::chrono::duration<double>(o_.poll_s));
          continue;
        }
        cancel(jobs);
        return queued.error();
      }
      squeue_failures = 0;
      if (queued->empty()) break;
      std::this_thread::sleep_for(std::chrono::duration<double>(o_.poll_s));
    }
    collect();  // the last tasks' records, written before they left the queue
    todo = waiting;
  }
  return {};
}

}  // namespace aerie::campaign
