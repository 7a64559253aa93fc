#include "apps/derivatives_command.hpp"

#include "apps/derivatives_output.hpp"
#include "dynamics/forced_oscillation.hpp"
#include "dynamics/free_flight_identification.hpp"
#include "dynamics/history_table.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

namespace redyn::apps {
namespace {

struct DerivativesOptions {
  std::vector<std::string> histories;
  std::string motion;  ///< empty: the case's motion.kind when it is one run's, else pitch
  std::optional<double> omega, k, reference_length, speed;
  std::optional<double> amplitude_deg, mean_deg, phase_deg;
  std::optional<double> plunge_amplitude, plunge_phase_deg;
  int periods = 0;
  int skip_periods = 0;
  double tolerance = 1e-3;
  std::string column;  ///< free: the degree of freedom
  double start_time = -std::numeric_limits<double>::infinity();
  std::optional<double> inertia, dynamic_pressure, reference_area;
  std::string case_file;  ///< default: case.resolved.yaml beside the history, when present
  bool no_case = false;
  std::string output;
  bool json = false;
};

/// What case.resolved.yaml (beside the history, optional) tells about the run.
struct CaseInfo {
  std::string path;
  std::optional<double> reference_length, speed, alpha_deg, dynamic_pressure;
  // An optional `motion:` section (kind, omega, k, amplitude_deg, mean_alpha_deg, phase_deg,
  // plunge_amplitude), read when present.
  std::optional<std::string> kind;
  std::optional<double> omega, k, amplitude_deg, mean_alpha_deg, phase_deg, plunge_amplitude;
};

std::optional<double> number_at(const YAML::Node& node, const char* key) {
  if (!node || !node.IsMap() || !node[key]) return std::nullopt;
  return node[key].as<double>();
}

CaseInfo read_case(const DerivativesOptions& o) {
  CaseInfo info;
  if (o.no_case) return info;
  std::string path = o.case_file;
  if (path.empty()) {
    const auto beside =
        std::filesystem::path(o.histories.front()).parent_path() / "case.resolved.yaml";
    if (!std::filesystem::exists(beside)) return info;
    path = beside.string();
  }
  info.path = path;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const YAML::Node freestream = root["freestream"];
    const double gamma = number_at(root["gas"], "gamma").value_or(1.4);
    const double density = number_at(freestream, "density").value_or(1.0);
    const double pressure = number_at(freestream, "pressure").value_or(1.0 / gamma);
    if (const auto mach = number_at(freestream, "mach")) {
      info.speed = *mach * std::sqrt(gamma * pressure / density);
      info.dynamic_pressure = 0.5 * density * *info.speed * *info.speed;
    }
    info.alpha_deg = number_at(freestream, "alpha_deg");
    info.reference_length = number_at(root["loads"], "reference_length");
    const YAML::Node motion = root["motion"];
    if (motion && motion.IsMap()) {
      if (motion["kind"]) info.kind = motion["kind"].as<std::string>();
      info.omega = number_at(motion, "omega");
      info.k = number_at(motion, "k");
      info.amplitude_deg = number_at(motion, "amplitude_deg");
      info.mean_alpha_deg = number_at(motion, "mean_alpha_deg");
      info.phase_deg = number_at(motion, "phase_deg");
      info.plunge_amplitude = number_at(motion, "plunge_amplitude");
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
  }
  return info;
}

/// omega, k, L and V from the options, then the case, then the defaults (L = 1).
dynamics::ForcedMotion frequency_of(const DerivativesOptions& o, const CaseInfo& c) {
  dynamics::ForcedMotion m;
  m.reference_length = o.reference_length.value_or(c.reference_length.value_or(1.0));
  std::optional<double> omega = o.omega, k = o.k, speed = o.speed;
  if (!omega && !k) {
    omega = c.omega;
    k = c.k;
  }
  if (!speed) speed = c.speed;
  const std::string where = c.path.empty() ? std::string() : fmt::format(" (or in {})", c.path);
  if (omega && k) {
    const double implied = *omega * m.reference_length / (2.0 * *k);
    if (o.speed && std::abs(*o.speed - implied) > 1e-9 * implied) {
      throw std::runtime_error(
          fmt::format("--omega {}, --k {} and --reference-length {} imply speed {}, not --speed {}",
                      *omega, *k, m.reference_length, implied, *o.speed));
    }
    speed = implied;
  } else if (omega) {
    if (!speed) {
      throw std::runtime_error(
          fmt::format("with --omega, the speed is needed for k = omega L / (2 V): give --speed "
                      "or --k{}",
                      where));
    }
    k = *omega * m.reference_length / (2.0 * *speed);
  } else if (k) {
    if (!speed) {
      throw std::runtime_error(fmt::format(
          "with --k, the speed is needed for omega = 2 k V / L: give --speed or --omega{}", where));
    }
    omega = 2.0 * *k * *speed / m.reference_length;
  } else {
    throw std::runtime_error(
        fmt::format("the motion frequency is needed: give --omega or --k{}", where));
  }
  m.omega = *omega;
  m.speed = *speed;
  return m;
}

void print_summary(const std::string& what, const std::vector<std::pair<std::string, double>>& v,
                   const std::string& output) {
  std::string line = what;
  for (const auto& [name, value] : v) line += fmt::format("\n  {} = {:.6g}", name, value);
  fmt::print("{}\n-> {}\n", line, output);
}

int run_free(const DerivativesOptions& o, const CaseInfo& c, const std::string& output) {
  if (o.histories.size() != 1) {
    throw std::runtime_error("--motion free takes one history");
  }
  const dynamics::HistoryTable h = dynamics::read_history_csv(o.histories[0]);
  FreeOscillationReport r;
  r.source = o.histories[0];
  r.column = o.column.empty() ? h.first_of({"alpha_deg", "theta_deg"}) : o.column;
  if (r.column.empty()) {
    throw std::runtime_error(fmt::format(
        "{}: no alpha_deg or theta_deg column; choose the degree of freedom with --column",
        r.source));
  }
  const auto time = h.column("time");
  const auto x = h.column(r.column);
  std::size_t first = 0;
  while (first < time.size() && time[first] < o.start_time) ++first;
  r.start_time = first < time.size() ? time[first] : o.start_time;
  const std::span<const double> t_used = time.subspan(first);
  const std::span<const double> x_used = x.subspan(first);
  try {
    r.fit = dynamics::fit_damped_oscillation(t_used, x_used);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(fmt::format("{}: column {}: {}", r.source, r.column, e.what()));
  }
  r.decrement = dynamics::amplitude_decrement(t_used, x_used);
  if (o.inertia) {
    dynamics::PitchDynamicsParameters p;
    p.inertia = *o.inertia;
    p.reference_length = o.reference_length.value_or(c.reference_length.value_or(1.0));
    p.reference_area = o.reference_area.value_or(p.reference_length);
    const std::optional<double> speed = o.speed ? o.speed : c.speed;
    if (!speed) throw std::runtime_error("--inertia needs --speed (or a case file) as well");
    p.speed = *speed;
    const std::optional<double> q = o.dynamic_pressure ? o.dynamic_pressure : c.dynamic_pressure;
    if (!q) {
      throw std::runtime_error("--inertia needs --dynamic-pressure (or a case file) as well");
    }
    p.dynamic_pressure = *q;
    r.model = p;
  }
  const nlohmann::ordered_json j = free_oscillation_json(r);
  write_json_atomically(output, j);
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    std::vector<std::pair<std::string, double>> v = {
        {"omega_d", r.fit.omega_d}, {"zeta", r.fit.zeta}, {"log_decrement", r.fit.log_decrement}};
    if (r.model) {
      v.emplace_back("Cm_alpha", j["Cm_alpha"].get<double>());
      v.emplace_back("Cm_q_plus_Cm_alphadot", j["Cm_q_plus_Cm_alphadot"].get<double>());
    }
    print_summary(fmt::format("redyn derivatives {}: free oscillation of {}", r.source, r.column),
                  v, output);
  }
  return 0;
}

int run_derivatives(const DerivativesOptions& options) {
  DerivativesOptions o = options;
  const CaseInfo c = read_case(o);
  if (o.motion.empty()) {
    const bool single = c.kind && (*c.kind == "pitch" || *c.kind == "plunge" || *c.kind == "yaw");
    o.motion = single && o.histories.size() == 1 ? *c.kind : "pitch";
  }
  const bool pair = o.motion == "pitch_plunge";
  const std::size_t wanted = pair ? 2 : 1;
  if (o.histories.size() != wanted) {
    throw std::runtime_error(fmt::format("--motion {} takes {} history file(s), got {}", o.motion,
                                         wanted, o.histories.size()));
  }
  const std::string output =
      !o.output.empty()
          ? o.output
          : (std::filesystem::path(o.histories.front()).parent_path() / "derivatives.json")
                .string();
  if (o.motion == "free") return run_free(o, c, output);

  dynamics::ForcedMotion base = frequency_of(o, c);
  base.mean_alpha_deg = o.mean_deg.value_or(c.mean_alpha_deg.value_or(c.alpha_deg.value_or(0.0)));
  base.phase_deg = o.phase_deg.value_or(c.phase_deg.value_or(0.0));
  dynamics::ForcedMotion pitch = base;
  pitch.kind = dynamics::ForcedMotion::Kind::Pitch;
  pitch.amplitude_deg = o.amplitude_deg.value_or(c.amplitude_deg.value_or(0.0));
  dynamics::ForcedMotion plunge = base;
  plunge.kind = dynamics::ForcedMotion::Kind::Plunge;
  plunge.plunge_amplitude = o.plunge_amplitude.value_or(c.plunge_amplitude.value_or(0.0));
  if (pair) plunge.phase_deg = o.plunge_phase_deg.value_or(0.0);
  dynamics::ForcedMotion yaw = pitch;
  yaw.kind = dynamics::ForcedMotion::Kind::Yaw;

  dynamics::HarmonicSettings s;
  s.periods = o.periods;
  s.skip_periods = o.skip_periods;
  s.tolerance = o.tolerance;
  // A held start (steps at t = 0) is not part of the forced motion.
  const dynamics::HistoryTable first =
      dynamics::without_held_rows(dynamics::read_history_csv(o.histories[0]));
  dynamics::Derivatives d;
  if (pair) {
    d = dynamics::extract_derivatives(
        first, pitch, dynamics::without_held_rows(dynamics::read_history_csv(o.histories[1])),
        plunge, s);
  } else {
    d = dynamics::extract_derivatives(first,
                                      o.motion == "pitch" ? pitch
                                      : o.motion == "yaw" ? yaw
                                                          : plunge,
                                      s);
  }
  const nlohmann::ordered_json j = derivatives_json(d, o.tolerance);
  write_json_atomically(output, j);
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    print_summary(
        fmt::format("redyn derivatives {}: {} at k = {:.6g}, {} period(s), {}", o.histories[0],
                    d.motion, d.k, d.periods_used,
                    !d.periodic_change
                        ? std::string("periodicity not checked (needs two analysed periods)")
                    : d.periodic ? std::string("periodic")
                                 : fmt::format("NOT periodic (change {:.3g} >= {:.3g})",
                                               *d.periodic_change, o.tolerance)),
        d.values, output);
  }
  return 0;
}

}  // namespace

void analyse_forced_run(const std::string& history, const std::string& motion, int periods,
                        std::optional<double> tolerance) {
  DerivativesOptions o;
  o.histories = {history};
  o.motion = motion;
  o.periods = periods;
  if (tolerance) o.tolerance = *tolerance;
  run_derivatives(o);
}

void add_derivatives_command(CLI::App& app, std::function<int()>& action) {
  auto o = std::make_shared<DerivativesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "derivatives",
      "Dynamic stability derivatives from a forced-oscillation history (pitch, plunge, yaw, or "
      "a pitch and a plunge run), or frequency and damping of a free oscillation "
      "(docs/derivatives.md)");
  cmd->add_option("history", o->histories,
                  "History CSV (history.csv of redyn run); pitch_plunge: the pitch run, then "
                  "the plunge run")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--motion", o->motion,
                  "pitch, plunge, yaw, pitch_plunge or free (default: the case's motion.kind "
                  "when it is pitch, plunge or yaw, else pitch)")
      ->check(CLI::IsMember({"pitch", "plunge", "yaw", "pitch_plunge", "free"}));
  cmd->add_option("--omega", o->omega, "Motion angular frequency, radians per time unit")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--k", o->k, "Reduced frequency omega L / (2 V) (instead of --omega)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--reference-length", o->reference_length,
                  "L of k and of q L / (2 V) (default: the case's loads.reference_length, or 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--speed", o->speed, "Free-stream speed V (default: from the case)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--amplitude", o->amplitude_deg,
                  "Pitch or yaw amplitude A, degrees (default: the case's, else measured from "
                  "the alpha_deg column, or for yaw from theta_deg)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mean", o->mean_deg,
                  "Mean angle of attack alpha0, degrees (default: the case's freestream alpha)");
  cmd->add_option("--phase", o->phase_deg,
                  "Motion phase phi in alpha = alpha0 + A sin(omega t + phi), degrees (default 0)");
  cmd->add_option("--plunge-amplitude", o->plunge_amplitude,
                  "Plunge amplitude H, length units (default: measured from the y column)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--plunge-phase", o->plunge_phase_deg,
                  "pitch_plunge: phase of the plunge run, degrees (default 0)");
  cmd->add_option("--periods", o->periods, "Whole periods analysed, the last ones (default: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--skip-periods", o->skip_periods,
                  "Start-up periods discarded from the start (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--tolerance", o->tolerance,
                  "Periodic when the last two periods' harmonics differ by less than this, "
                  "relative to the first-harmonic amplitude (default 1e-3)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--column", o->column, "free: the degree of freedom (default alpha_deg)");
  cmd->add_option("--start-time", o->start_time, "free: ignore samples before this time");
  cmd->add_option("--inertia", o->inertia,
                  "free: pitch inertia I about the pivot, for the equivalent linear derivatives")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dynamic-pressure", o->dynamic_pressure, "free: q_inf (default: from the case)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--reference-area", o->reference_area, "free: S (default: L)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--case", o->case_file,
                  "Case file with the run's free stream and reference length (default: "
                  "case.resolved.yaml beside the history, when there is one)");
  cmd->add_flag("--no-case", o->no_case, "Do not read a case file");
  cmd->add_option("-o,--output", o->output,
                  "Output JSON (default: derivatives.json beside the history)");
  cmd->add_flag("--json", o->json, "Also print the JSON on standard output");
  cmd->callback([o, &action] { action = [o] { return run_derivatives(*o); }; });
}

}  // namespace redyn::apps
