#include "apps/sweep_runner.hpp"

#include "apps/atomic_file.hpp"
#include "apps/sweep_results.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace redyn::apps {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal) { g_stop_signal = signal; }

/// Installs the stop handlers for its lifetime (without SA_RESTART, so sleeps end early).
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < m_signals.size(); ++i) {
      sigaction(m_signals[i], &action, &m_previous[i]);
    }
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < m_signals.size(); ++i)
      sigaction(m_signals[i], &m_previous[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  std::array<int, 3> m_signals{SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> m_previous{};
};

/// FNV-1a, 64 bits, as 16 hex digits: identifies the case a finished folder ran.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02d}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02d}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

/// A child process: argv and environment are built before fork(), so that the child only
/// calls async-signal-safe functions until exec.
pid_t spawn(const std::string& executable, const std::vector<std::string>& args,
            const std::string& log, const std::vector<std::string>& environment) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(executable.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (const auto& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out < 0) throw std::runtime_error(log + ": cannot write: " + std::strerror(errno));
  const pid_t parent = ::getpid();
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(out);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // A sweep killed outright takes its cases with it.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    struct sigaction defaults {};
    defaults.sa_handler = SIG_DFL;
    sigemptyset(&defaults.sa_mask);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &defaults, nullptr);
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execve(executable.c_str(), argv.data(), envp.data());
    const char message[] = "redyn sweep: cannot execute the redyn binary\n";
    [[maybe_unused]] const ssize_t written = ::write(2, message, sizeof message - 1);
    ::_exit(127);
  }
  ::close(out);
  return pid;
}

/// Where a task stands.
enum class State { Pending, Running, Ok, Failed, Skipped };

struct Task {
  const SweepCase* run = nullptr;
  bool is_case = true;
  int dependency = -1;  ///< task index of its steady pre-run
  State state = State::Pending;
  bool reused = false;
  pid_t pid = -1;
  int stage = 0;  ///< 0: redyn run, 1: redyn derivatives
  int exit_code = 0;
  std::string derivatives = "none";
  Clock::time_point start;
};

std::string exit_text(int status) {
  if (WIFEXITED(status)) return fmt::format("exit code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return "stopped";
}

/// Moves a partial folder aside, then removes it.
void clear_folder(const std::string& dir) {
  std::error_code error;
  if (!fs::exists(dir, error)) return;
  const std::string aside = dir + ".partial";
  fs::remove_all(aside, error);
  fs::rename(dir, aside, error);
  fs::remove_all(error ? dir : aside, error);
  if (fs::exists(dir)) throw std::runtime_error(dir + ": cannot remove the unfinished case folder");
}

}  // namespace

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

std::pair<int, int> default_split(int cores, long long nodes) {
  cores = std::max(cores, 1);
  const long long wanted = (nodes + 49999) / 50000;
  const int threads = static_cast<int>(std::clamp<long long>(wanted, 1, cores));
  return {std::max(1, cores / threads), threads};
}

SweepOutcome run_sweep(const SweepSettings& settings, const SweepPlan& plan,
                       const SweepRunOptions& options) {
  std::vector<Task> tasks;
  for (const SweepCase& s : plan.steady) {
    Task t;
    t.run = &s;
    t.is_case = false;
    tasks.push_back(t);
  }
  for (const SweepCase& c : plan.cases) {
    Task t;
    t.run = &c;
    t.dependency = c.steady;
    tasks.push_back(t);
  }
  const auto dependency_yaml = [&](const Task& t) {
    return t.dependency >= 0 ? tasks[static_cast<std::size_t>(t.dependency)].run->case_yaml
                             : std::string();
  };

  // Resume: keep the folders that finished the same case; clear the others.
  SweepOutcome outcome;
  outcome.cases = static_cast<int>(plan.cases.size());
  for (Task& t : tasks) {
    const std::string& dir = t.run->dir;
    const auto marker = read_complete_marker(dir);
    const bool same = marker &&
                      marker->value("case_yaml_hash", "") == fingerprint(t.run->case_yaml) &&
                      marker->value("steady_yaml_hash", "") ==
                          (t.dependency >= 0 ? fingerprint(dependency_yaml(t)) : std::string()) &&
                      read_text(dir + "/" + kCaseFile) == t.run->case_yaml;
    const bool ok = same && marker->value("status", "") == "ok";
    if (same && (ok || !options.retry_failed)) {
      t.state = ok ? State::Ok : State::Failed;
      t.reused = true;
      if (t.is_case) ++outcome.reused;
    } else {
      clear_folder(dir);
    }
  }
  // A pre-run whose cases are all finished is not needed again.
  for (std::size_t i = 0; i < plan.steady.size(); ++i) {
    Task& s = tasks[i];
    if (s.state != State::Pending) continue;
    const bool needed = std::any_of(tasks.begin(), tasks.end(), [&](const Task& t) {
      return t.dependency == static_cast<int>(i) && t.state == State::Pending;
    });
    if (!needed) s.state = State::Skipped;
  }

  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    // Several cases at once must not all be pinned to the first cores.
    if (options.concurrency > 1 &&
        (entry.starts_with("OMP_PROC_BIND=") || entry.starts_with("OMP_PLACES="))) {
      continue;
    }
    environment.push_back(entry);
  }
  if (options.concurrency > 1) environment.push_back("OMP_PROC_BIND=false");

  const int total = outcome.cases;
  int finished = outcome.reused;
  int finished_now = 0;
  double case_seconds = 0.0;  // wall time of the cases finished in this run
  const Clock::time_point start = Clock::now();
  fmt::print("redyn sweep {}: {} cases", settings.name, total);
  if (!plan.steady.empty()) fmt::print(" from {} steady pre-runs", plan.steady.size());
  fmt::print(", {} at a time x {} thread(s) -> {}\n", options.concurrency, options.threads_per_case,
             plan.output_dir);
  if (outcome.reused > 0) {
    fmt::print("resuming: {} of {} cases already finished\n", outcome.reused, total);
  }
  std::fflush(stdout);

  const auto label = [&](const Task& t) {
    std::string text = t.run->id;
    for (std::size_t p = 0; p < settings.parameters.size(); ++p) {
      if (t.run->values[p]) {
        text += " " + settings.parameters[p].name + "=" + value_text(*t.run->values[p]);
      }
    }
    return text;
  };
  const auto relative = [&](const std::string& path) {
    return fs::path(path).lexically_relative(plan.output_dir).string();
  };
  const auto report = [&](const Task& t, const std::string& what) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (!t.is_case) {
      fmt::print("  {} (steady pre-run): {}; elapsed {}\n", label(t), what, duration(elapsed));
    } else {
      // At the rate of this run's finished cases; until as many finished as run at once (they
      // finish together), from their mean wall time shared among the slots.
      const int remaining = total - finished;
      const double seconds =
          finished_now >= options.concurrency
              ? elapsed / finished_now * remaining
              : case_seconds / std::max(finished_now, 1) * remaining / options.concurrency;
      const std::string eta = finished_now > 0 ? duration(seconds) : std::string("?");
      fmt::print("[{}/{}] {}: {}; elapsed {}, ETA {}\n", finished, total, label(t), what,
                 duration(elapsed), eta);
    }
    std::fflush(stdout);
  };
  const auto launch = [&](Task& t) {
    const std::string& dir = t.run->dir;
    const std::string log = dir + "/" + kCaseLog;
    if (t.stage == 0) {
      fs::create_directories(dir);
      write_file_atomically(dir + "/" + kCaseFile, t.run->case_yaml);
      t.start = Clock::now();
      t.pid = spawn(options.executable,
                    {"--threads", std::to_string(options.threads_per_case), "run",
                     dir + "/" + kCaseFile, "-o", dir},
                    log, environment);
    } else {
      t.pid = spawn(
          options.executable,
          {"--threads", "1", "derivatives", dir + "/history.csv", "--motion", t.run->motion_kind,
           // The last periods - skip_periods whole periods: the history starts one step after
           // t = 0, so skipping from its start would leave one period fewer.
           settings.oscillation.enabled ? "--periods" : "--skip-periods",
           std::to_string(settings.oscillation.enabled
                              ? settings.oscillation.periods - settings.oscillation.skip_periods
                              : 0),
           "--tolerance", fmt::format("{:.17g}", settings.oscillation.tolerance), "-o",
           dir + "/derivatives.json"},
          log, environment);
    }
    t.state = State::Running;
  };
  const auto finish = [&](Task& t, bool ok) {
    const double seconds = std::chrono::duration<double>(Clock::now() - t.start).count();
    nlohmann::ordered_json marker;
    marker["status"] = ok ? "ok" : "failed";
    marker["exit_code"] = t.exit_code;
    marker["derivatives"] = t.derivatives;
    marker["seconds"] = seconds;
    marker["case_yaml_hash"] = fingerprint(t.run->case_yaml);
    marker["steady_yaml_hash"] =
        t.dependency >= 0 ? fingerprint(dependency_yaml(t)) : std::string();
    write_file_atomically(t.run->dir + "/" + kCompleteMarker, marker.dump(2) + "\n");
    t.state = ok ? State::Ok : State::Failed;
    t.pid = -1;
    if (t.is_case) {
      ++finished;
      ++finished_now;
      case_seconds += seconds;
    }
    write_sweep_results(settings, plan);
    std::string what = ok ? fmt::format("ok ({})", duration(seconds))
                          : fmt::format("FAILED ({}; see {})", exit_text(t.exit_code),
                                        relative(t.run->dir + "/" + kCaseLog));
    if (ok && t.derivatives.starts_with("failed")) {
      what += fmt::format(", derivatives failed (see {})", relative(t.run->dir + "/" + kCaseLog));
    }
    report(t, what);
  };

  write_sweep_results(settings, plan);
  const StopSignals signals;
  int running = 0;
  while (true) {
    if (g_stop_signal != 0) {
      for (Task& t : tasks) {
        if (t.state == State::Running && t.pid > 0) ::kill(t.pid, SIGTERM);
      }
      for (Task& t : tasks) {
        if (t.state == State::Running && t.pid > 0) {
          int status = 0;
          while (::waitpid(t.pid, &status, 0) < 0 && errno == EINTR) {
          }
        }
      }
      throw std::runtime_error(fmt::format(
          "stopped by signal {}: {} of {} cases finished (kept in {}); run the same command "
          "again to resume",
          static_cast<int>(g_stop_signal), finished, total, plan.output_dir));
    }
    // Start what can start: pre-runs first (they come first), each case after its pre-run.
    for (Task& t : tasks) {
      if (running >= options.concurrency) break;
      if (t.state != State::Pending) continue;
      if (t.dependency >= 0) {
        const Task& d = tasks[static_cast<std::size_t>(t.dependency)];
        if (d.state == State::Failed) {
          t.state = State::Failed;
          ++finished;
          report(t, fmt::format("FAILED: its steady pre-run {} failed (see {})", d.run->id,
                                relative(d.run->dir + "/" + kCaseLog)));
          outcome.failures.push_back(fmt::format("{} (its steady pre-run {} failed: {})", t.run->id,
                                                 d.run->id, relative(d.run->dir + "/" + kCaseLog)));
          continue;
        }
        if (d.state != State::Ok) continue;
      }
      launch(t);
      ++running;
    }
    if (running == 0) break;

    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it =
        std::find_if(tasks.begin(), tasks.end(), [&](const Task& t) { return t.pid == pid; });
    if (it == tasks.end()) continue;
    Task& t = *it;
    const bool success = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (t.stage == 0) {
      t.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (g_stop_signal != 0) continue;  // stopped by us: no marker
      const bool forced =
          t.is_case && (t.run->motion_kind == "pitch" || t.run->motion_kind == "plunge" ||
                        t.run->motion_kind == "yaw");
      if (success && forced) {
        t.stage = 1;
        launch(t);
        continue;
      }
      if (success && t.is_case && !t.run->motion_kind.empty()) {
        t.derivatives =
            "none: motion " + t.run->motion_kind + " is not a single forced oscillation";
      }
      --running;
      finish(t, success);
      if (!success) {
        outcome.failures.push_back(
            fmt::format("{} ({})", t.run->id, relative(t.run->dir + "/" + kCaseLog)));
      }
    } else {
      if (g_stop_signal != 0) continue;
      t.derivatives = success ? "ok" : "failed: " + exit_text(status);
      --running;
      finish(t, true);
    }
  }
  for (const Task& t : tasks) {
    if (t.is_case && t.state == State::Failed) ++outcome.failed;
    if (t.is_case && t.state == State::Failed && t.reused) {
      outcome.failures.push_back(
          fmt::format("{} ({}, from an earlier run; --retry-failed runs it again)", t.run->id,
                      relative(t.run->dir + "/" + kCaseLog)));
    }
  }
  write_sweep_results(settings, plan);
  return outcome;
}

}  // namespace redyn::apps
