/// \file Worker processes, per-run hard time limit, resumable results, progress with ETA (runner.h).
#include "bench/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "core/error.h"

namespace regrasp::bench {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

volatile sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

/// Installs SIGINT/SIGTERM handlers for the lifetime of the object, restoring the old ones after.
class StopSignals final {
 public:
  StopSignals() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

/// Progress on stderr: a redrawn bar (tty) or one line per finished run.
class Progress final {
 public:
  Progress(int total, int skipped, int jobs, const RunnerOptions& o)
      : total_(total), jobs_(jobs), bar_(o.progress_bar), quiet_(o.quiet) {
    if (!quiet_ && skipped > 0)
      std::cerr << "bench: " << skipped << " runs already in results.csv (resuming), " << total << " to run\n";
  }
  void finished(const RunResult& r, int running) {
    ++done_;
    ok_ += r.success();
    if (quiet_) return;
    if (bar_) {
      std::cerr << "\r\033[K" << line(r) << "\n";
      draw(running);
    } else {
      std::cerr << "[" << done_ << "/" << total_ << "] " << line(r) << "  (elapsed " << clock_text(since(t0_))
                << ", ETA " << clock_text(eta()) << ")\n";
    }
  }
  void tick(int running) {
    if (quiet_ || !bar_ || since(last_draw_) < 0.5) return;
    draw(running);
  }
  void close() {
    if (!quiet_ && bar_) std::cerr << "\n";
  }

 private:
  [[nodiscard]] double eta() const {
    if (done_ == 0) return -1;
    return since(t0_) / done_ * (total_ - done_);
  }
  static std::string line(const RunResult& r) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f s", r.wall_s);
    return r.spec.suite + "/" + r.spec.scene + " " + r.spec.method + " seed " + std::to_string(r.spec.seed) +
           ": " + (r.success() ? "ok" : r.status) + " " + buf;
  }
  void draw(int running) {
    last_draw_ = Clock::now();
    const int width = 30;
    const int fill = total_ ? width * done_ / total_ : width;
    std::ostringstream o;
    o << "\r\033[K[" << std::string(fill, '#') << std::string(width - fill, '.') << "] " << done_ << "/" << total_
      << " " << (total_ ? 100 * done_ / total_ : 100) << "%  ok " << ok_ << "  running " << running << "/" << jobs_
      << "  elapsed " << clock_text(since(t0_)) << "  ETA " << clock_text(eta());
    std::cerr << o.str() << std::flush;
  }

  int total_, jobs_;
  bool bar_, quiet_;
  int done_ = 0, ok_ = 0;
  Clock::time_point t0_ = Clock::now();
  Clock::time_point last_draw_ = Clock::now() - std::chrono::seconds(10);
};

/// A running worker.
struct Job final {
  RunSpec spec;
  Clock::time_point start;
  std::filesystem::path plan_json;
  bool killed = false;
};

std::string file_part(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

/// fork + exec of the worker in its own process group, stdout/stderr to `log`.
pid_t spawn(const std::filesystem::path& exe, const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> argv_s{exe.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw InputError(std::string("bench: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in >= 0) dup2(in, 0);
    if (out >= 0) {
      dup2(out, 1);
      dup2(out, 2);
    }
    execv(argv[0], argv.data());
    std::fprintf(stderr, "bench: cannot execute %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  setpgid(pid, pid);  // also in the parent: no race with kill(-pid)
  return pid;
}

RunResult collect(const Job& job, int wait_status, double wall_s) {
  RunResult r;
  r.spec = job.spec;
  r.load_avg = machine_load();
  r.wall_s = wall_s;
  r.time_s = wall_s;
  r.exit_code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  if (job.killed) {
    r.status = "timeout";
    return r;
  }
  if (r.exit_code == 2) {
    r.status = "bad_input";
    return r;
  }
  const RunResult seen_by_parent = r;
  try {
    read_plan_summary(job.plan_json, r);
  } catch (const InputError&) {
    r = seen_by_parent;
    r.status = "crashed";
    return r;
  }
  if (r.status.empty()) r.status = r.solved ? "solved" : "failed";
  if (r.solved && !r.validated && r.status == "solved") r.status = "not_validated";
  return r;
}

}  // namespace

std::filesystem::path self_executable() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("bench: cannot read /proc/self/exe (" + ec.message() + "); pass --worker PATH");
  return p;
}

std::vector<std::string> worker_args(const RunSpec& spec, const RunnerOptions& o, const std::filesystem::path& plan_json) {
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", o.time_limit);
  std::vector<std::string> a{"plan", spec.scene_file, "--method", spec.method, "--seed", std::to_string(spec.seed),
                             "--time-limit", limit, "-o", plan_json.string()};
  if (!o.replay) a.push_back("--no-replay");
  return a;
}

RunSummary run_all(const std::vector<RunSpec>& specs, const RunnerOptions& options) {
  namespace fs = std::filesystem;
  if (!(options.time_limit > 0.0)) throw InputError("bench: --time-limit must be a positive number of seconds");
  if (!(options.grace >= 0.0)) throw InputError("bench: grace must be >= 0 s");
  if (options.jobs < 1) throw InputError("bench: --jobs must be >= 1");
  const fs::path exe = options.worker.empty() ? self_executable() : options.worker;
  if (::access(exe.c_str(), X_OK) != 0)
    throw InputError("bench: --worker " + exe.string() + ": not an executable file");
  fs::create_directories(options.out);
  const fs::path csv = options.out / "results.csv";
  const auto done_keys = finished_keys(csv);

  std::vector<RunSpec> todo;
  RunSummary summary;
  std::set<std::string> queued;
  for (const auto& s : specs) {
    if (done_keys.count(s.key())) {
      ++summary.skipped;
    } else if (queued.insert(s.key()).second) {
      todo.push_back(s);
    }
  }
  const auto t0 = Clock::now();
  Progress progress(static_cast<int>(todo.size()), summary.skipped, options.jobs, options);
  StopSignals stop_signals;
  std::map<pid_t, Job> running;
  size_t next = 0;
  const double hard_limit = options.time_limit + options.grace;
  while ((next < todo.size() && !g_stop) || !running.empty()) {
    while (!g_stop && next < todo.size() && static_cast<int>(running.size()) < options.jobs) {
      Job job;
      job.spec = todo[next++];
      const fs::path dir = options.out / "runs" / file_part(job.spec.suite) / file_part(job.spec.scene);
      fs::create_directories(dir);
      const std::string stem = file_part(job.spec.method) + "_s" + std::to_string(job.spec.seed);
      job.plan_json = dir / (stem + ".json");
      fs::remove(job.plan_json);  // never read a stale plan of an interrupted run
      job.start = Clock::now();
      const pid_t pid = spawn(exe, worker_args(job.spec, options, job.plan_json), dir / (stem + ".log"));
      running.emplace(pid, std::move(job));
    }
    if (g_stop) {  // interrupted: kill what runs, keep what finished
      for (auto& [pid, job] : running) kill(-pid, SIGKILL);
      for (auto& [pid, job] : running) waitpid(pid, nullptr, 0);
      running.clear();
      summary.interrupted = true;
      break;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      Job job = std::move(running.at(pid));
      running.erase(pid);
      kill(-pid, SIGKILL);  // leftovers of the worker's process group, if any
      const RunResult r = collect(job, status, since(job.start));
      append_result(csv, r);
      ++summary.finished;
      summary.succeeded += r.success();
      summary.judged += r.search_validated.has_value();
      summary.judge_differs += r.judge_differs();
      progress.finished(r, static_cast<int>(running.size()));
      continue;
    }
    for (auto& [p, job] : running)
      if (!job.killed && since(job.start) > hard_limit) {
        kill(-p, SIGKILL);
        job.killed = true;
      }
    progress.tick(static_cast<int>(running.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  progress.close();
  summary.wall_s = since(t0);
  return summary;
}

}  // namespace regrasp::bench
