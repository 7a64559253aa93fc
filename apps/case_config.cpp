#include "apps/case_config.hpp"

#include "apps/config_messages.hpp"
#include "dynamics/periodicity_monitor.hpp"
#include "mesh/generators/generator_spec.hpp"
#include "mesh/mesh_error.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

namespace redyn::apps {

namespace {

namespace fs = std::filesystem;
using dynamics::BodySettings;
using dynamics::BoundarySettings;
using dynamics::DofSettings;
using dynamics::FlowCase;
using dynamics::ForcedMotionSettings;
using dynamics::InitialSettings;
using dynamics::IntegratorSettings;
using dynamics::MovingBodySettings;
using dynamics::NumericsSettings;
using dynamics::OutputSettings;
using dynamics::StateSettings;
using dynamics::TimeSettings;

// ---------------------------------------------------------------------------------------------
// Names of the enumerations, shared by the parser and the writer so that they cannot disagree.

template <class E>
struct Choice {
  std::string_view name;
  E value;
};

constexpr std::array kInitialKinds{
    Choice<InitialSettings::Kind>{"freestream", InitialSettings::Kind::Freestream},
    Choice<InitialSettings::Kind>{"riemann", InitialSettings::Kind::Riemann},
    Choice<InitialSettings::Kind>{"isentropic_vortex", InitialSettings::Kind::IsentropicVortex},
    Choice<InitialSettings::Kind>{"solution", InitialSettings::Kind::Solution}};
constexpr std::array kAxes{Choice<int>{"x", 0}, Choice<int>{"y", 1}, Choice<int>{"z", 2}};
constexpr std::array kBoundaryKinds{
    Choice<BoundarySettings::Kind>{"slip_wall", BoundarySettings::Kind::SlipWall},
    Choice<BoundarySettings::Kind>{"farfield", BoundarySettings::Kind::Farfield},
    Choice<BoundarySettings::Kind>{"supersonic_inflow", BoundarySettings::Kind::SupersonicInflow},
    Choice<BoundarySettings::Kind>{"supersonic_outflow", BoundarySettings::Kind::SupersonicOutflow},
    Choice<BoundarySettings::Kind>{"pressure_outlet", BoundarySettings::Kind::PressureOutlet},
    Choice<BoundarySettings::Kind>{"symmetry", BoundarySettings::Kind::Symmetry}};
constexpr std::array kFluxes{
    Choice<NumericsSettings::Flux>{"roe", NumericsSettings::Flux::Roe},
    Choice<NumericsSettings::Flux>{"hllc", NumericsSettings::Flux::Hllc},
    Choice<NumericsSettings::Flux>{"ausm+up", NumericsSettings::Flux::AusmPlusUp}};
constexpr std::array kGradients{
    Choice<NumericsSettings::Gradient>{"green_gauss", NumericsSettings::Gradient::GreenGauss},
    Choice<NumericsSettings::Gradient>{"green_gauss_plain",
                                       NumericsSettings::Gradient::GreenGaussPlain},
    Choice<NumericsSettings::Gradient>{"least_squares", NumericsSettings::Gradient::LeastSquares}};
constexpr std::array kLimiters{
    Choice<NumericsSettings::Limiter>{"none", NumericsSettings::Limiter::None},
    Choice<NumericsSettings::Limiter>{"barth_jespersen", NumericsSettings::Limiter::BarthJespersen},
    Choice<NumericsSettings::Limiter>{"venkatakrishnan",
                                      NumericsSettings::Limiter::Venkatakrishnan},
    Choice<NumericsSettings::Limiter>{"venkatakrishnan_wang",
                                      NumericsSettings::Limiter::VenkatakrishnanWang},
    Choice<NumericsSettings::Limiter>{"van_albada", NumericsSettings::Limiter::VanAlbada}};
constexpr std::array kWallPressures{
    Choice<NumericsSettings::WallPressure>{"interior", NumericsSettings::WallPressure::Interior},
    Choice<NumericsSettings::WallPressure>{"reflection",
                                           NumericsSettings::WallPressure::Reflection}};
constexpr std::array kTimeModes{
    Choice<TimeSettings::Mode>{"steady", TimeSettings::Mode::Steady},
    Choice<TimeSettings::Mode>{"unsteady", TimeSettings::Mode::Unsteady}};
constexpr std::array kSteadySchemes{
    Choice<TimeSettings::SteadyScheme>{"multistage", TimeSettings::SteadyScheme::Multistage},
    Choice<TimeSettings::SteadyScheme>{"implicit", TimeSettings::SteadyScheme::Implicit}};
constexpr std::array kRelaxations{
    Choice<TimeSettings::Relaxation>{"per_node", TimeSettings::Relaxation::PerNode},
    Choice<TimeSettings::Relaxation>{"uniform", TimeSettings::Relaxation::Uniform}};
constexpr std::array kUnsteadySchemes{
    Choice<TimeSettings::UnsteadyScheme>{"rk3", TimeSettings::UnsteadyScheme::Rk3},
    Choice<TimeSettings::UnsteadyScheme>{"dual_time", TimeSettings::UnsteadyScheme::DualTime}};
constexpr std::array kDofModes{Choice<DofSettings::Mode>{"free", DofSettings::Mode::Free},
                               Choice<DofSettings::Mode>{"locked", DofSettings::Mode::Locked}};
constexpr std::array kCouplings{
    Choice<MovingBodySettings::Coupling>{"strong", MovingBodySettings::Coupling::Strong},
    Choice<MovingBodySettings::Coupling>{"loose", MovingBodySettings::Coupling::Loose}};
constexpr std::array kAttitudes{
    Choice<IntegratorSettings::Attitude>{"quaternion", IntegratorSettings::Attitude::Quaternion},
    Choice<IntegratorSettings::Attitude>{"euler_angles",
                                         IntegratorSettings::Attitude::EulerAngles}};
constexpr std::array kForcedKinds{
    Choice<ForcedMotionSettings::Kind>{"pitch", ForcedMotionSettings::Kind::Pitch},
    Choice<ForcedMotionSettings::Kind>{"plunge", ForcedMotionSettings::Kind::Plunge},
    Choice<ForcedMotionSettings::Kind>{"pitch_plunge", ForcedMotionSettings::Kind::PitchPlunge},
    Choice<ForcedMotionSettings::Kind>{"yaw", ForcedMotionSettings::Kind::Yaw}};
/// Degrees of freedom by name, in dynamics::Dof order (pitch: nose-up about -z).
constexpr std::array<std::string_view, 6> kDofNames{"x", "y", "z", "roll", "yaw", "pitch"};
constexpr std::array kGridMotions{Choice<bool>{"fixed", false}, Choice<bool>{"body", true}};
constexpr std::array kInterfaceCouplings{
    Choice<dynamics::InterfaceSettings::Coupling>{
        "extrapolation", dynamics::InterfaceSettings::Coupling::Extrapolation},
    Choice<dynamics::InterfaceSettings::Coupling>{
        "conservative", dynamics::InterfaceSettings::Coupling::Conservative}};
constexpr std::array kPartnerStates{
    Choice<dynamics::InterfaceSettings::PartnerStates>{
        "nodal", dynamics::InterfaceSettings::PartnerStates::Nodal},
    Choice<dynamics::InterfaceSettings::PartnerStates>{
        "gradient", dynamics::InterfaceSettings::PartnerStates::Gradient},
    Choice<dynamics::InterfaceSettings::PartnerStates>{
        "mean_gradient", dynamics::InterfaceSettings::PartnerStates::MeanGradient}};
constexpr std::array kInnerJacobians{Choice<bool>{"frozen", false}, Choice<bool>{"updated", true}};
constexpr std::array kImplicitJacobians{Choice<bool>{"matrix_free", false},
                                        Choice<bool>{"stored", true}};
constexpr std::array kProgress{
    Choice<OutputSettings::Progress>{"auto", OutputSettings::Progress::Auto},
    Choice<OutputSettings::Progress>{"always", OutputSettings::Progress::Always},
    Choice<OutputSettings::Progress>{"never", OutputSettings::Progress::Never}};

template <class E, std::size_t N>
std::string_view name_of(const std::array<Choice<E>, N>& choices, E value) {
  for (const auto& choice : choices) {
    if (choice.value == value) {
      return choice.name;
    }
  }
  // Only reachable with a value cast from outside the enumeration.
  throw std::invalid_argument("resolved_case_yaml: invalid enumeration value");
}

// ---------------------------------------------------------------------------------------------
// Keys of every map of the schema.

using Keys = std::span<const std::string_view>;

constexpr std::array<std::string_view, 15> kTopKeys{
    "name", "mesh",  "renumber", "gas",  "freestream", "initial", "boundaries", "numerics",
    "time", "loads", "output",   "body", "motion",     "grids",   "chimera"};
constexpr std::array<std::string_view, 4> kGridKeys{"name", "mesh", "motion", "boundaries"};
constexpr std::array<std::string_view, 2> kChimeraKeys{"interfaces", "overset"};
constexpr std::array<std::string_view, 7> kInterfaceKeys{
    "name", "a", "b", "coupling", "partner_states", "gap_tolerance", "normal_opposition"};
constexpr std::array<std::string_view, 2> kInterfaceSideKeys{"grid", "patch"};
constexpr std::array<std::string_view, 4> kOversetKeys{"grids", "hole_offset", "fringe_donors",
                                                       "max_walk_steps"};
constexpr std::array<std::string_view, 3> kOversetGridKeys{"grid", "wall", "outer"};
constexpr std::array<std::string_view, 12> kBodyKeys{
    "name", "reference_point", "mass",     "inertia",  "centre_of_mass", "pivot", "gravity",
    "dofs", "initial",         "coupling", "attitude", "release"};
constexpr std::array<std::string_view, 5> kBodyInitialKeys{"position", "alpha_deg", "euler_deg",
                                                           "velocity", "angular_velocity"};
constexpr std::array<std::string_view, 5> kReleaseKeys{
    "residual_drop_orders", "coefficient_tolerance", "coefficient_window", "max_steps", "cfl"};
constexpr std::array<std::string_view, 9> kMotionKeys{"kind",
                                                      "omega",
                                                      "k",
                                                      "amplitude_deg",
                                                      "mean_alpha_deg",
                                                      "phase_deg",
                                                      "plunge_amplitude",
                                                      "plunge_phase_deg",
                                                      "periodicity"};
constexpr std::array<std::string_view, 3> kPeriodicityKeys{"tolerance", "startup_periods",
                                                           "analysis_periods"};
constexpr std::array<std::string_view, 1> kGasKeys{"gamma"};
constexpr std::array<std::string_view, 5> kFreestreamKeys{"mach", "alpha_deg", "beta_deg",
                                                          "density", "pressure"};
constexpr std::array<std::string_view, 1> kFreestreamInitialKeys{"type"};
constexpr std::array<std::string_view, 5> kRiemannKeys{"type", "axis", "position", "left", "right"};
constexpr std::array<std::string_view, 4> kVortexKeys{"type", "center", "strength", "radius"};
constexpr std::array<std::string_view, 2> kSolutionKeys{"type", "file"};
constexpr std::array<std::string_view, 3> kStateKeys{"density", "velocity", "pressure"};
constexpr std::array<std::string_view, 2> kOutletKeys{"type", "pressure"};
constexpr std::array<std::string_view, 14> kNumericsKeys{"flux",
                                                         "entropy_fix",
                                                         "linear_wave_fix",
                                                         "order",
                                                         "gradient",
                                                         "limiter",
                                                         "venkatakrishnan_k",
                                                         "positivity_safeguard",
                                                         "a_posteriori_fallback",
                                                         "first_order_steps",
                                                         "freeze_limiter_after",
                                                         "venkatakrishnan_length",
                                                         "wang_epsilon",
                                                         "wall_pressure"};
constexpr std::array<std::string_view, 27> kTimeKeys{"mode",
                                                     "cfl",
                                                     "cfl_start",
                                                     "cfl_ramp_steps",
                                                     "cfl_adapt",
                                                     "end_time",
                                                     "max_steps",
                                                     "residual_drop_orders",
                                                     "divergence_orders",
                                                     "divergence_growth_factor",
                                                     "coefficient_tolerance",
                                                     "coefficient_window",
                                                     "scheme",
                                                     "implicit_sweeps",
                                                     "implicit_jacobian",
                                                     "krylov_iterations",
                                                     "krylov_tolerance",
                                                     "max_relative_change",
                                                     "relaxation",
                                                     "local_cfl_adaptation",
                                                     "unsteady_scheme",
                                                     "time_step",
                                                     "inner_iterations",
                                                     "inner_tolerance",
                                                     "inner_cfl",
                                                     "inner_extrapolation",
                                                     "inner_jacobian"};
constexpr std::array<std::string_view, 4> kLoadKeys{"patches", "reference_area", "reference_length",
                                                    "moment_point"};
constexpr std::array<std::string_view, 4> kOutputKeys{"history_interval", "solution_interval",
                                                      "surface", "progress"};

// ---------------------------------------------------------------------------------------------
// Ranges of numbers, with the text that messages show.

/// \brief Bounds of a double, each optional and open or closed.
struct Range {
  std::optional<double> low;
  bool low_open = false;
  std::optional<double> high;
  bool high_open = false;
};

constexpr Range kAnyNumber{};
constexpr Range kPositive{0.0, true, std::nullopt, false};
constexpr Range kNonNegative{0.0, false, std::nullopt, false};
constexpr Range kAboveOne{1.0, true, std::nullopt, false};
constexpr Range kFraction{0.0, false, 1.0, true};

/// \brief Closed bounds of an integer; the upper one defaults to what an int holds.
struct IntRange {
  long long low = 0;
  long long high = INT_MAX;
};

std::string format_double(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string describe(const Range& range) {
  if (range.low && range.high) {
    return "in " + std::string(range.low_open ? "(" : "[") + format_double(*range.low) + ", " +
           format_double(*range.high) + (range.high_open ? ")" : "]");
  }
  if (range.low) {
    return (range.low_open ? "> " : ">= ") + format_double(*range.low);
  }
  if (range.high) {
    return (range.high_open ? "< " : "<= ") + format_double(*range.high);
  }
  return "any finite number";
}

bool contains(const Range& range, double value) {
  if (range.low && (range.low_open ? !(value > *range.low) : !(value >= *range.low))) {
    return false;
  }
  if (range.high && (range.high_open ? !(value < *range.high) : !(value <= *range.high))) {
    return false;
  }
  return true;
}

std::string describe(const IntRange& range) {
  if (range.high == INT_MAX) {
    return ">= " + std::to_string(range.low);
  }
  return "in [" + std::to_string(range.low) + ", " + std::to_string(range.high) + "]";
}

/// \brief YAML allows an explicit '+' sign, std::from_chars does not: strips one (but not "+-").
std::string_view strip_plus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  return text;
}

std::optional<double> to_double(std::string_view text) {
  // YAML's spellings of infinity and not-a-number, so that they are reported as not finite.
  for (const std::string_view inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    if (text == inf) {
      return std::numeric_limits<double>::infinity();
    }
  }
  for (const std::string_view inf : {"-.inf", "-.Inf", "-.INF"}) {
    if (text == inf) {
      return -std::numeric_limits<double>::infinity();
    }
  }
  for (const std::string_view nan : {".nan", ".NaN", ".NAN"}) {
    if (text == nan) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }
  text = strip_plus(text);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> to_integer(std::string_view text) {
  text = strip_plus(text);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

// ---------------------------------------------------------------------------------------------
// Messages.

std::string join(Keys keys) { return join_names(keys); }

template <class E, std::size_t N>
std::string join(const std::array<Choice<E>, N>& choices) {
  std::string text;
  for (const auto& choice : choices) {
    if (!text.empty()) {
      text += ", ";
    }
    text += choice.name;
  }
  return text;
}

std::string describe(const YAML::Node& node) { return describe_yaml_node(node); }

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// ---------------------------------------------------------------------------------------------
// Reading.

/// \brief One key of a map with its value and its dotted path, e.g. "numerics.flux".
struct Entry {
  std::string key;
  std::string path;
  YAML::Node key_node;
  YAML::Node value;
};

/// \brief The entries of one map of the case file (null counts as an empty map, so that a
///        section whose keys are all commented out still parses).
struct Section {
  std::string path;  ///< "" for the top level
  YAML::Mark mark;   ///< where the map is, for messages about missing keys
  std::vector<Entry> entries;

  const Entry* find(std::string_view key) const {
    for (const auto& entry : entries) {
      if (entry.key == key) {
        return &entry;
      }
    }
    return nullptr;
  }
};

/// \brief Turns YAML nodes into settings, reporting every problem as a CaseError with the file,
///        the position and the dotted key.
class CaseReader {
 public:
  explicit CaseReader(std::string source)
      : source_(std::move(source)), display_(source_.empty() ? "<case text>" : source_) {}

  FlowCase read(const std::string& yaml_text);

 private:
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    std::ostringstream out;
    out << display_;
    if (!mark.is_null()) {
      out << ':' << mark.line + 1 << ':' << mark.column + 1;
    }
    out << ": " << message;
    throw CaseError(out.str());
  }

  [[noreturn]] void fail_key(const YAML::Mark& mark, const std::string& path,
                             const std::string& message) const {
    fail(mark, "key '" + path + "': " + message);
  }

  /// \brief Where problems with a value are shown: at the value, except when there is none
  ///        (`key:`), where yaml-cpp marks the start of the next line; then at the key.
  static YAML::Mark value_mark(const Entry& entry) {
    const bool at_key = entry.value.IsNull() || entry.value.Mark().is_null();
    return at_key ? entry.key_node.Mark() : entry.value.Mark();
  }

  [[noreturn]] void fail_at(const Entry& entry, const std::string& message) const {
    fail_key(value_mark(entry), entry.path, message);
  }

  Section section(const YAML::Node& node, const std::string& path, const YAML::Mark& mark) const;
  Section section(const Entry& entry) const {
    return section(entry.value, entry.path, value_mark(entry));
  }
  void check_keys(const Section& section, Keys allowed) const;
  void fail_unknown(const Entry& entry, const Section& section, Keys allowed) const;

  double number(const Entry& entry, const Range& range) const;
  double number(const YAML::Node& node, const std::string& path, const YAML::Mark& mark,
                const Range& range) const;
  int integer(const Entry& entry, const IntRange& range) const;
  bool boolean(const Entry& entry) const;
  std::string text(const Entry& entry) const;
  std::array<double, 3> vector(const Entry& entry) const;
  template <class E, std::size_t N>
  E choice(const Entry& entry, const std::array<Choice<E>, N>& choices) const;

  // Reads `key` of `section` into `target` when it is there; returns whether it was.
  bool read(const Section& s, std::string_view key, double& target, const Range& range) const {
    const Entry* entry = s.find(key);
    if (entry) {
      target = number(*entry, range);
    }
    return entry != nullptr;
  }
  bool read(const Section& s, std::string_view key, int& target, const IntRange& range) const {
    const Entry* entry = s.find(key);
    if (entry) {
      target = integer(*entry, range);
    }
    return entry != nullptr;
  }
  bool read(const Section& s, std::string_view key, bool& target) const {
    const Entry* entry = s.find(key);
    if (entry) {
      target = boolean(*entry);
    }
    return entry != nullptr;
  }
  bool read(const Section& s, std::string_view key, std::array<double, 3>& target) const {
    const Entry* entry = s.find(key);
    if (entry) {
      target = vector(*entry);
    }
    return entry != nullptr;
  }
  template <class E, std::size_t N>
  bool read(const Section& s, std::string_view key, E& target,
            const std::array<Choice<E>, N>& choices) const {
    const Entry* entry = s.find(key);
    if (entry) {
      target = choice(*entry, choices);
    }
    return entry != nullptr;
  }

  std::string mesh(const Entry& entry) const;
  void read_freestream(const Section& s, FlowCase& flow_case) const;
  void read_initial(const Section& s, InitialSettings& initial) const;
  StateSettings read_state(const Section& s) const;
  void read_boundaries(const Section& s, std::map<std::string, BoundarySettings>& boundaries) const;
  void read_grids(const Entry& entry, FlowCase& flow_case) const;
  void read_chimera(const Section& s, FlowCase& flow_case) const;
  std::vector<std::string> names(const Entry& entry) const;
  std::vector<Section> sections(const Entry& entry) const;
  void read_numerics(const Section& s, NumericsSettings& numerics) const;
  void read_time(const Section& s, TimeSettings& time) const;
  void read_loads(const Section& s, FlowCase& flow_case) const;
  void read_output(const Section& s, OutputSettings& output) const;
  void read_body(const Section& s, FlowCase& flow_case) const;
  void read_motion(const Section& s, FlowCase& flow_case) const;
  void read_periodicity(const Section& s, FlowCase& flow_case) const;

  std::string source_;   ///< the case file: default name and folder of relative mesh paths
  std::string display_;  ///< how messages name it
};

Section CaseReader::section(const YAML::Node& node, const std::string& path,
                            const YAML::Mark& mark) const {
  Section result{path, mark, {}};
  if (node.IsNull()) {
    return result;
  }
  if (!node.IsMap()) {
    if (path.empty()) {
      fail(mark, "expected a map of settings at the top level, got " + describe(node));
    }
    fail_key(mark, path, "expected a map, got " + describe(node));
  }
  // yaml-cpp keeps every entry of a map with a repeated key but lookups see only one of them,
  // so repeated keys are caught here rather than silently dropping a setting.
  for (const auto& item : node) {
    const YAML::Node& key = item.first;
    if (!key.IsScalar()) {
      fail(key.Mark(), (path.empty() ? std::string("top level") : "key '" + path + "'") +
                           ": expected a plain key, got " + describe(key));
    }
    Entry entry{key.Scalar(), join_path(path, key.Scalar()), key, item.second};
    if (const Entry* first = result.find(entry.key)) {
      fail_key(key.Mark(), entry.path,
               "duplicate key (first given at line " +
                   std::to_string(first->key_node.Mark().line + 1) + ")");
    }
    result.entries.push_back(std::move(entry));
  }
  return result;
}

void CaseReader::fail_unknown(const Entry& entry, const Section& s, Keys allowed) const {
  std::string message = "unknown key" + did_you_mean(entry.key, allowed);
  message += s.path.empty() ? "; allowed top-level keys: " : "; allowed keys in '" + s.path + "': ";
  message += join(allowed);
  fail_key(entry.key_node.Mark(), entry.path, message);
}

void CaseReader::check_keys(const Section& s, Keys allowed) const {
  for (const auto& entry : s.entries) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) == allowed.end()) {
      fail_unknown(entry, s, allowed);
    }
  }
}

double CaseReader::number(const YAML::Node& node, const std::string& path, const YAML::Mark& mark,
                          const Range& range) const {
  if (!node.IsScalar()) {
    fail_key(mark, path, "expected a number, got " + describe(node));
  }
  const std::optional<double> value = to_double(node.Scalar());
  if (!value) {
    fail_key(mark, path, "expected a number, got " + describe(node));
  }
  if (!std::isfinite(*value)) {
    fail_key(mark, path, "expected a finite number, got " + describe(node));
  }
  if (!contains(range, *value)) {
    fail_key(mark, path, "out of range: must be " + describe(range) + ", got " + node.Scalar());
  }
  return *value;
}

double CaseReader::number(const Entry& entry, const Range& range) const {
  return number(entry.value, entry.path, value_mark(entry), range);
}

int CaseReader::integer(const Entry& entry, const IntRange& range) const {
  if (!entry.value.IsScalar()) {
    fail_at(entry, "expected an integer, got " + describe(entry.value));
  }
  const std::string_view digits = strip_plus(entry.value.Scalar());
  const bool integer_syntax =
      !digits.empty() && digits.find_first_not_of("0123456789", digits.front() == '-' ? 1 : 0) ==
                             std::string_view::npos;
  if (!integer_syntax || digits == "-") {
    fail_at(entry, "expected an integer, got " + describe(entry.value));
  }
  // Integer syntax that does not fit a long long is certainly beyond an int as well.
  const std::optional<long long> value = to_integer(digits);
  if (!value || *value < range.low || *value > range.high) {
    const bool beyond_int = value ? *value > INT_MAX : digits.front() != '-';
    const std::string bound =
        beyond_int && range.high == INT_MAX ? "<= " + std::to_string(INT_MAX) : describe(range);
    fail_at(entry, "out of range: must be " + bound + ", got " + entry.value.Scalar());
  }
  return static_cast<int>(*value);
}

bool CaseReader::boolean(const Entry& entry) const {
  bool value = false;
  if (!entry.value.IsScalar() || !YAML::convert<bool>::decode(entry.value, value)) {
    fail_at(entry, "expected true or false, got " + describe(entry.value));
  }
  return value;
}

std::string CaseReader::text(const Entry& entry) const {
  if (!entry.value.IsScalar()) {
    fail_at(entry, "expected a string, got " + describe(entry.value));
  }
  if (entry.value.Scalar().empty()) {
    fail_at(entry, "must not be empty");
  }
  return entry.value.Scalar();
}

std::array<double, 3> CaseReader::vector(const Entry& entry) const {
  if (!entry.value.IsSequence() || entry.value.size() < 2 || entry.value.size() > 3) {
    const std::size_t size = entry.value.IsSequence() ? entry.value.size() : 0;
    const std::string got = !entry.value.IsSequence() ? describe(entry.value)
                            : size == 1               ? std::string("a list of 1 entry")
                                        : "a list of " + std::to_string(size) + " entries";
    fail_at(entry, "expected a list of 2 or 3 numbers ([x, y] or [x, y, z]), got " + got);
  }
  std::array<double, 3> result{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < entry.value.size(); ++i) {
    const YAML::Node component = entry.value[i];
    const YAML::Mark mark = component.Mark().is_null() ? entry.value.Mark() : component.Mark();
    result[i] = number(component, entry.path + "[" + std::to_string(i) + "]", mark, kAnyNumber);
  }
  return result;
}

template <class E, std::size_t N>
E CaseReader::choice(const Entry& entry, const std::array<Choice<E>, N>& choices) const {
  if (entry.value.IsScalar()) {
    for (const auto& item : choices) {
      if (item.name == entry.value.Scalar()) {
        return item.value;
      }
    }
  }
  fail_at(entry, "unknown value " + describe(entry.value) + "; allowed values: " + join(choices));
}

std::string CaseReader::mesh(const Entry& entry) const {
  std::string given = text(entry);
  // The same precedence as load_mesh(): an existing file wins over a generator spec.
  const fs::path path(given);
  const fs::path candidate = path.is_absolute() ? path : fs::path(source_).parent_path() / path;
  std::error_code error;
  if (fs::is_regular_file(candidate, error)) {
    const fs::path absolute = fs::absolute(candidate, error);
    // Absolute, so that the resolved case names the same file from any folder.
    return (error ? candidate : absolute).lexically_normal().string();
  }
  try {
    if (mesh::is_generator_name(mesh::parse_generator_spec(given).name)) {
      return given;
    }
  } catch (const mesh::MeshError& e) {
    const std::string name = given.substr(0, given.find('('));
    if (mesh::is_generator_name(name)) {
      fail_at(entry, std::string("malformed generator spec: ") + e.what());
    }
  }
  fail_at(entry, "no such mesh file '" + candidate.string() +
                     "' and not a generator spec (see `redyn mesh generators`)");
}

void CaseReader::read_freestream(const Section& s, FlowCase& flow_case) const {
  check_keys(s, kFreestreamKeys);
  auto& freestream = flow_case.freestream;
  read(s, "mach", freestream.mach, kNonNegative);
  read(s, "alpha_deg", freestream.alpha_deg, kAnyNumber);
  read(s, "beta_deg", freestream.beta_deg, kAnyNumber);
  read(s, "density", freestream.density, kPositive);
  freestream.pressure_given = read(s, "pressure", freestream.pressure, kPositive);
  // Non-dimensional default: speed of sound 1 with density 1, whatever gamma is.
  if (!freestream.pressure_given) {
    freestream.pressure = 1.0 / flow_case.gas.gamma;
  }
}

StateSettings CaseReader::read_state(const Section& s) const {
  check_keys(s, kStateKeys);
  StateSettings state;
  read(s, "density", state.density, kPositive);
  read(s, "velocity", state.velocity);
  read(s, "pressure", state.pressure, kPositive);
  return state;
}

void CaseReader::read_initial(const Section& s, InitialSettings& initial) const {
  read(s, "type", initial.kind, kInitialKinds);
  Keys allowed = kFreestreamInitialKeys;
  if (initial.kind == InitialSettings::Kind::Riemann) {
    allowed = kRiemannKeys;
  }
  if (initial.kind == InitialSettings::Kind::IsentropicVortex) {
    allowed = kVortexKeys;
  }
  if (initial.kind == InitialSettings::Kind::Solution) {
    allowed = kSolutionKeys;
  }
  for (const auto& entry : s.entries) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end()) {
      continue;
    }
    // A key of another initial type is most likely left over from switching types: say so.
    const auto in = [&entry](Keys keys) {
      return std::find(keys.begin(), keys.end(), entry.key) != keys.end();
    };
    const std::string_view owner = in(kRiemannKeys)    ? "riemann"
                                   : in(kVortexKeys)   ? "isentropic_vortex"
                                   : in(kSolutionKeys) ? "solution"
                                                       : "";
    if (owner.empty()) {
      fail_unknown(entry, s, allowed);
    }
    const Entry* type = s.find("type");
    fail_key(
        entry.key_node.Mark(), entry.path,
        "applies only to initial type " + std::string(owner) + ", but the type is " +
            std::string(type ? name_of(kInitialKinds, initial.kind) : "freestream (the default)"));
  }
  read(s, "axis", initial.axis, kAxes);
  read(s, "position", initial.position, kAnyNumber);
  if (const Entry* left = s.find("left")) {
    initial.left = read_state(section(*left));
  }
  if (const Entry* right = s.find("right")) {
    initial.right = read_state(section(*right));
  }
  read(s, "center", initial.vortex_center);
  read(s, "strength", initial.vortex_strength, kAnyNumber);
  read(s, "radius", initial.vortex_radius, kPositive);
  if (initial.kind == InitialSettings::Kind::Solution) {
    const Entry* file = s.find("file");
    if (!file) {
      fail_key(s.mark, s.path + ".file",
               "missing required key: the solution.cgns (of a run on the same mesh) to start "
               "from");
    }
    // Absolute, like the mesh, so that the resolved case names the same file from any folder;
    // the file is read (and checked against the mesh) when the run starts.
    const fs::path path(text(*file));
    const fs::path candidate = path.is_absolute() ? path : fs::path(source_).parent_path() / path;
    std::error_code error;
    const fs::path absolute = fs::absolute(candidate, error);
    initial.file = (error ? candidate : absolute).lexically_normal().string();
  }
}

void CaseReader::read_boundaries(const Section& s,
                                 std::map<std::string, BoundarySettings>& boundaries) const {
  if (s.entries.empty()) {
    fail_key(s.mark, s.path, "at least one patch is required, e.g. 'wall: {type: slip_wall}'");
  }
  for (const auto& patch : s.entries) {
    if (patch.key.empty()) {
      fail_key(patch.key_node.Mark(), patch.path, "empty patch name");
    }
    const Section fields = section(patch);
    // Typos first (a misspelt "type" is better reported as such than as a missing type).
    check_keys(fields, kOutletKeys);
    BoundarySettings boundary;
    if (!read(fields, "type", boundary.kind, kBoundaryKinds)) {
      fail_key(fields.mark, patch.path + ".type",
               "missing required key; allowed values: " + join(kBoundaryKinds));
    }
    const bool outlet = boundary.kind == BoundarySettings::Kind::PressureOutlet;
    if (const Entry* pressure = fields.find("pressure"); pressure && !outlet) {
      fail_key(pressure->key_node.Mark(), pressure->path,
               "applies only to type pressure_outlet, but the type is " +
                   std::string(name_of(kBoundaryKinds, boundary.kind)));
    }
    boundary.pressure_given = read(fields, "pressure", boundary.pressure, kPositive);
    if (outlet && !boundary.pressure_given) {
      fail_key(fields.mark, patch.path + ".pressure",
               "missing required key: type pressure_outlet needs a static pressure (> 0)");
    }
    boundaries.emplace(patch.key, boundary);
  }
}

std::vector<std::string> CaseReader::names(const Entry& entry) const {
  if (!entry.value.IsSequence()) {
    fail_at(entry, "expected a list of names, got " + describe(entry.value));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < entry.value.size(); ++i) {
    const Entry item{"", entry.path + "[" + std::to_string(i) + "]", entry.key_node,
                     entry.value[i]};
    out.push_back(text(item));
    if (std::count(out.begin(), out.end(), out.back()) > 1) {
      fail_at(item, "'" + out.back() + "' listed twice");
    }
  }
  return out;
}

std::vector<Section> CaseReader::sections(const Entry& entry) const {
  if (!entry.value.IsSequence() || entry.value.size() == 0) {
    fail_at(entry, "expected a non-empty list of maps, got " + describe(entry.value));
  }
  std::vector<Section> out;
  for (std::size_t i = 0; i < entry.value.size(); ++i) {
    const YAML::Node item = entry.value[i];
    const std::string path = entry.path + "[" + std::to_string(i) + "]";
    out.push_back(section(item, path, item.Mark().is_null() ? entry.key_node.Mark() : item.Mark()));
  }
  return out;
}

void CaseReader::read_grids(const Entry& entry, FlowCase& flow_case) const {
  for (const Section& s : sections(entry)) {
    check_keys(s, kGridKeys);
    dynamics::GridSettings grid;
    const Entry* name = s.find("name");
    if (!name) fail_key(s.mark, join_path(s.path, "name"), "missing required key: the grid's name");
    grid.name = text(*name);
    for (const auto& other : flow_case.grids) {
      if (other.name == grid.name) fail_at(*name, "a second grid named '" + grid.name + "'");
    }
    const Entry* mesh_entry = s.find("mesh");
    if (!mesh_entry) {
      fail_key(s.mark, join_path(s.path, "mesh"),
               "missing required key: a mesh file or a generator spec");
    }
    grid.mesh = mesh(*mesh_entry);
    read(s, "motion", grid.moves_with_body, kGridMotions);
    // A grid bounded only by its interfaces (a disc inside an annulus) has no own patches; the
    // run checks that every patch of the mesh has a condition or an interface.
    if (const Entry* boundaries = s.find("boundaries")) {
      read_boundaries(section(*boundaries), grid.boundaries);
    }
    flow_case.grids.push_back(std::move(grid));
  }
}

void CaseReader::read_chimera(const Section& s, FlowCase& flow_case) const {
  check_keys(s, kChimeraKeys);
  auto& chimera = flow_case.chimera;
  const auto grid_name = [&](const Section& where, const std::string& what) {
    const Entry* e = where.find("grid");
    if (!e) fail_key(where.mark, join_path(where.path, "grid"), "missing required key: " + what);
    const std::string name = text(*e);
    bool found = false;
    std::vector<std::string_view> known;
    for (const auto& g : flow_case.grids) {
      found = found || g.name == name;
      known.push_back(g.name);
    }
    if (!found) fail_at(*e, "no grid '" + name + "'; grids: " + join(known));
    return name;
  };
  if (const Entry* interfaces = s.find("interfaces")) {
    for (const Section& i : sections(*interfaces)) {
      check_keys(i, kInterfaceKeys);
      dynamics::InterfaceSettings settings;
      settings.name = "interface" + std::to_string(chimera.interfaces.size());
      if (const Entry* name = i.find("name")) settings.name = text(*name);
      for (const auto& other : chimera.interfaces) {
        if (other.name == settings.name) {
          fail_key(i.mark, join_path(i.path, "name"),
                   "a second interface named '" + settings.name + "'");
        }
      }
      for (const char* side : {"a", "b"}) {
        const Entry* e = i.find(side);
        if (!e) {
          fail_key(i.mark, join_path(i.path, side),
                   "missing required key: {grid: NAME, patch: NAME} of the common surface");
        }
        const Section sec = section(*e);
        check_keys(sec, kInterfaceSideKeys);
        const std::string grid = grid_name(sec, "the grid of this side");
        const Entry* patch = sec.find("patch");
        if (!patch) {
          fail_key(sec.mark, join_path(sec.path, "patch"),
                   "missing required key: the patch on the common surface");
        }
        (side[0] == 'a' ? settings.grid_a : settings.grid_b) = grid;
        (side[0] == 'a' ? settings.patch_a : settings.patch_b) = text(*patch);
      }
      if (settings.grid_a == settings.grid_b) {
        fail_key(i.mark, i.path, "both sides are on grid '" + settings.grid_a + "'");
      }
      read(i, "coupling", settings.coupling, kInterfaceCouplings);
      read(i, "partner_states", settings.partner_states, kPartnerStates);
      if (settings.partner_states != dynamics::InterfaceSettings::PartnerStates::Nodal &&
          settings.coupling != dynamics::InterfaceSettings::Coupling::Extrapolation) {
        fail_at(*i.find("partner_states"),
                "partner states are those of eq. (1): only for 'coupling: extrapolation'");
      }
      read(i, "gap_tolerance", settings.gap_tolerance, kPositive);
      read(i, "normal_opposition", settings.min_normal_opposition, kFraction);
      chimera.interfaces.push_back(settings);
    }
  }
  if (const Entry* overset = s.find("overset")) {
    const Section o = section(*overset);
    check_keys(o, kOversetKeys);
    auto& settings = chimera.overset;
    settings.enabled = true;
    const Entry* grids = o.find("grids");
    if (!grids) {
      fail_key(o.mark, join_path(o.path, "grids"),
               "missing required key: the two overlapping grids, e.g. [{grid: background}, "
               "{grid: body, wall: [wall], outer: [farfield]}]");
    }
    const std::vector<Section> list = sections(*grids);
    if (list.size() != 2) {
      fail_at(*grids,
              "exactly two overlapping grids are supported, got " + std::to_string(list.size()));
    }
    for (std::size_t k = 0; k < 2; ++k) {
      check_keys(list[k], kOversetGridKeys);
      settings.grids[k].grid = grid_name(list[k], "the overlapping grid");
      if (const Entry* wall = list[k].find("wall")) settings.grids[k].wall = names(*wall);
      if (const Entry* outer = list[k].find("outer")) settings.grids[k].outer = names(*outer);
    }
    if (settings.grids[0].grid == settings.grids[1].grid) {
      fail_at(*grids, "both overlapping grids are '" + settings.grids[0].grid + "'");
    }
    read(o, "hole_offset", settings.hole_offset, kNonNegative);
    read(o, "fringe_donors", settings.fringe_donors);
    read(o, "max_walk_steps", settings.max_walk_steps, IntRange{1, 100000});
  }
  if (chimera.interfaces.empty() && !chimera.overset.enabled) {
    fail_key(s.mark, s.path, "give 'interfaces' (common surfaces) and/or 'overset'");
  }
}

void CaseReader::read_numerics(const Section& s, NumericsSettings& numerics) const {
  check_keys(s, kNumericsKeys);
  read(s, "flux", numerics.flux, kFluxes);
  read(s, "entropy_fix", numerics.entropy_fix, kFraction);
  read(s, "linear_wave_fix", numerics.linear_wave_fix, kFraction);
  read(s, "order", numerics.order, IntRange{1, 2});
  read(s, "gradient", numerics.gradient, kGradients);
  read(s, "limiter", numerics.limiter, kLimiters);
  read(s, "venkatakrishnan_k", numerics.venkatakrishnan_k, kPositive);
  read(s, "venkatakrishnan_length", numerics.venkatakrishnan_length, kNonNegative);
  read(s, "positivity_safeguard", numerics.positivity_safeguard);
  read(s, "a_posteriori_fallback", numerics.a_posteriori_fallback);
  read(s, "first_order_steps", numerics.first_order_steps, IntRange{0});
  read(s, "freeze_limiter_after", numerics.freeze_limiter_after, IntRange{0});
  read(s, "wang_epsilon", numerics.wang_epsilon, kPositive);
  read(s, "wall_pressure", numerics.wall_pressure, kWallPressures);
}

void CaseReader::read_time(const Section& s, TimeSettings& time) const {
  check_keys(s, kTimeKeys);
  read(s, "mode", time.mode, kTimeModes);
  read(s, "scheme", time.steady_scheme, kSteadySchemes);
  read(s, "implicit_sweeps", time.implicit_sweeps, IntRange{1, 100});
  read(s, "implicit_jacobian", time.implicit_jacobian_stored, kImplicitJacobians);
  read(s, "krylov_iterations", time.krylov_iterations, IntRange{0, 200});
  read(s, "krylov_tolerance", time.krylov_tolerance, Range{0.0, true, 1.0, true});
  read(s, "max_relative_change", time.max_relative_change, Range{0.0, true, 1.0, false});
  read(s, "relaxation", time.relaxation, kRelaxations);
  read(s, "local_cfl_adaptation", time.local_cfl_adaptation);
  read(s, "cfl", time.cfl, kPositive);
  read(s, "cfl_start", time.cfl_start, kNonNegative);
  read(s, "cfl_ramp_steps", time.cfl_ramp_steps, IntRange{0});
  read(s, "cfl_adapt", time.cfl_adapt);
  const bool end_time_given = read(s, "end_time", time.end_time, kNonNegative);
  read(s, "max_steps", time.max_steps, IntRange{1});
  read(s, "residual_drop_orders", time.residual_drop_orders, kPositive);
  read(s, "divergence_orders", time.divergence_orders, kPositive);
  read(s, "divergence_growth_factor", time.divergence_growth_factor, kAboveOne);
  read(s, "coefficient_tolerance", time.coefficient_tolerance, kNonNegative);
  read(s, "coefficient_window", time.coefficient_window, IntRange{1});
  read(s, "unsteady_scheme", time.unsteady_scheme, kUnsteadySchemes);
  const bool step_given = read(s, "time_step", time.time_step, kNonNegative);
  read(s, "inner_iterations", time.inner_iterations, IntRange{1, 100000});
  read(s, "inner_tolerance", time.inner_tolerance, kPositive);
  read(s, "inner_cfl", time.inner_cfl, kPositive);
  read(s, "inner_extrapolation", time.inner_extrapolation);
  read(s, "inner_jacobian", time.inner_jacobian_updated, kInnerJacobians);
  if (time.mode == TimeSettings::Mode::Unsteady &&
      time.unsteady_scheme == TimeSettings::UnsteadyScheme::DualTime && !(time.time_step > 0.0)) {
    if (step_given) {
      fail_at(*s.find("time_step"), "out of range: must be > 0 for dual_time, got " +
                                        s.find("time_step")->value.Scalar());
    }
    fail_key(s.find("unsteady_scheme")->key_node.Mark(), join_path(s.path, "time_step"),
             "missing required key: time.unsteady_scheme dual_time needs a physical time step "
             "(> 0)");
  }
  if (time.mode == TimeSettings::Mode::Unsteady && !(time.end_time > 0.0)) {
    if (end_time_given) {
      fail_at(*s.find("end_time"), "out of range: must be > 0 when time.mode is unsteady, got " +
                                       s.find("end_time")->value.Scalar());
    }
    fail_key(s.find("mode")->key_node.Mark(), join_path(s.path, "end_time"),
             "missing required key: time.mode unsteady needs an end time (> 0)");
  }
}

void CaseReader::read_loads(const Section& s, FlowCase& flow_case) const {
  check_keys(s, kLoadKeys);
  auto& loads = flow_case.loads;
  if (const Entry* patches = s.find("patches")) {
    if (!patches->value.IsSequence()) {
      fail_at(*patches, "expected a list of patch names, got " + describe(patches->value));
    }
    std::vector<std::string> names;
    for (std::size_t i = 0; i < patches->value.size(); ++i) {
      const YAML::Node item = patches->value[i];
      const Entry name{"", patches->path + "[" + std::to_string(i) + "]", patches->key_node, item};
      const std::string patch = text(name);
      bool known_patch = flow_case.boundaries.contains(patch);
      for (const auto& grid : flow_case.grids) {
        known_patch = known_patch || grid.boundaries.contains(patch);
      }
      if (!known_patch) {
        std::vector<std::string_view> known;
        for (const auto& boundary : flow_case.boundaries) {
          known.push_back(boundary.first);
        }
        for (const auto& grid : flow_case.grids) {
          for (const auto& boundary : grid.boundaries) known.push_back(boundary.first);
        }
        fail_at(name, "no boundary patch '" + patch + "'; patches in 'boundaries': " + join(known));
      }
      if (std::find(names.begin(), names.end(), patch) != names.end()) {
        fail_at(name, "patch '" + patch + "' listed twice (its loads would count twice)");
      }
      names.push_back(patch);
    }
    loads.patches = std::move(names);
  }
  read(s, "reference_area", loads.reference_area, kPositive);
  read(s, "reference_length", loads.reference_length, kPositive);
  read(s, "moment_point", loads.moment_point);
}

void CaseReader::read_output(const Section& s, OutputSettings& output) const {
  check_keys(s, kOutputKeys);
  read(s, "history_interval", output.history_interval, IntRange{0});
  read(s, "solution_interval", output.solution_interval, IntRange{0});
  read(s, "surface", output.surface);
  read(s, "progress", output.progress, kProgress);
}

void CaseReader::read_body(const Section& s, FlowCase& flow_case) const {
  check_keys(s, kBodyKeys);
  MovingBodySettings& motion = flow_case.motion;
  BodySettings& body = motion.body;
  motion.enabled = true;
  if (const Entry* name = s.find("name")) body.name = text(*name);
  read(s, "reference_point", body.reference_point);
  read(s, "mass", body.mass.mass, kPositive);
  if (const Entry* inertia = s.find("inertia")) {
    auto& tensor = body.mass.inertia;
    tensor = {{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}};
    if (inertia->value.IsScalar()) {
      const double i = number(*inertia, kPositive);
      tensor = {{{i, 0.0, 0.0}, {0.0, i, 0.0}, {0.0, 0.0, i}}};
    } else if (inertia->value.IsSequence() && inertia->value.size() == 3 &&
               inertia->value[0].IsSequence()) {
      for (std::size_t r = 0; r < 3; ++r) {
        const Entry row{"", inertia->path + "[" + std::to_string(r) + "]", inertia->key_node,
                        inertia->value[r]};
        const auto v = vector(row);
        for (int c = 0; c < 3; ++c) tensor[r][c] = v[c];
      }
    } else {
      const auto v = vector(*inertia);
      for (int k = 0; k < 3; ++k) tensor[k][k] = v[k];
    }
    // Symmetric positive definite (Sylvester: leading minors > 0).
    const auto& t = tensor;
    const bool symmetric = t[0][1] == t[1][0] && t[0][2] == t[2][0] && t[1][2] == t[2][1];
    const double m1 = t[0][0];
    const double m2 = t[0][0] * t[1][1] - t[0][1] * t[1][0];
    const double m3 = t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) -
                      t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
                      t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
    if (!symmetric || !(m1 > 0.0 && m2 > 0.0 && m3 > 0.0)) {
      fail_at(*inertia,
              "not a valid inertia tensor: give one number, the 3 principal moments (> 0), or a "
              "symmetric positive definite 3x3 list");
    }
  }
  read(s, "centre_of_mass", body.mass.centre_of_mass);
  body.pivot_given = read(s, "pivot", body.pivot);
  read(s, "gravity", body.gravity);
  for (auto& dof : body.dofs) dof.mode = DofSettings::Mode::Locked;
  if (const Entry* dofs = s.find("dofs")) {
    const Section d = section(*dofs);
    check_keys(d, kDofNames);
    for (std::size_t k = 0; k < kDofNames.size(); ++k) {
      read(d, kDofNames[k], body.dofs[k].mode, kDofModes);
    }
  }
  if (const Entry* initial = s.find("initial")) {
    const Section i = section(*initial);
    check_keys(i, kBodyInitialKeys);
    body.initial.position_given = read(i, "position", body.initial.position);
    const bool euler = read(i, "euler_deg", body.initial.euler_deg);
    double alpha = 0.0;
    if (read(i, "alpha_deg", alpha, kAnyNumber)) {
      if (euler) {
        fail_at(*i.find("alpha_deg"),
                "give alpha_deg (2-D nose-up pitch, euler_deg [0, 0, -alpha]) or euler_deg, "
                "not both");
      }
      body.initial.euler_deg = {0.0, 0.0, -alpha};
    }
    read(i, "velocity", body.initial.velocity);
    read(i, "angular_velocity", body.initial.angular_velocity);
  }
  read(s, "coupling", motion.coupling, kCouplings);
  read(s, "attitude", body.integrator.attitude, kAttitudes);
  if (const Entry* release = s.find("release")) {
    const Section r = section(*release);
    check_keys(r, kReleaseKeys);
    motion.hold = true;
    read(r, "residual_drop_orders", motion.hold_residual_drop_orders, kPositive);
    read(r, "coefficient_tolerance", motion.hold_coefficient_tolerance, kNonNegative);
    read(r, "coefficient_window", motion.hold_coefficient_window, IntRange{1});
    read(r, "max_steps", motion.hold_max_steps, IntRange{0});
    read(r, "cfl", motion.hold_cfl, kPositive);
  }
}

void CaseReader::read_motion(const Section& s, FlowCase& flow_case) const {
  check_keys(s, kMotionKeys);
  MovingBodySettings& motion = flow_case.motion;
  ForcedMotionSettings& f = motion.forced;
  if (!motion.enabled) {
    // No body section: a massless body about the moment point, everything else locked.
    motion.body.reference_point = flow_case.loads.moment_point;
    for (auto& dof : motion.body.dofs) dof.mode = DofSettings::Mode::Locked;
  }
  motion.enabled = true;
  motion.forced_given = true;
  read(s, "kind", f.kind, kForcedKinds);
  const bool omega = read(s, "omega", f.omega, kPositive);
  f.k_given = read(s, "k", f.k, kPositive);
  if (omega == f.k_given) {
    fail_key(s.mark, join_path(s.path, omega ? "k" : "omega"),
             omega ? "give the frequency once: omega or k, not both"
                   : "missing required key: the frequency, omega (rad per time unit) or the "
                     "reduced frequency k = omega L_ref / (2 V)");
  }
  read(s, "amplitude_deg", f.amplitude_deg, kAnyNumber);
  read(s, "mean_alpha_deg", f.mean_alpha_deg, kAnyNumber);
  read(s, "phase_deg", f.phase_deg, kAnyNumber);
  read(s, "plunge_amplitude", f.plunge_amplitude, kAnyNumber);
  read(s, "plunge_phase_deg", f.plunge_phase_deg, kAnyNumber);
  using Kind = ForcedMotionSettings::Kind;
  const bool yaw = f.kind == Kind::Yaw;
  // Pitch and yaw drive the attitude (yaw holds the mean pitch), plunge the y translation.
  const bool rotates = f.kind != Kind::Plunge;
  const bool plunge = f.kind == Kind::Plunge || f.kind == Kind::PitchPlunge;
  const auto& dofs = motion.body.dofs;
  if ((rotates && dofs[dynamics::RotationZ].mode == DofSettings::Mode::Free) ||
      (yaw && dofs[dynamics::RotationY].mode == DofSettings::Mode::Free) ||
      (plunge && dofs[dynamics::TranslationY].mode == DofSettings::Mode::Free)) {
    fail_key(s.mark, join_path(s.path, "kind"),
             "the forced motion drives a degree of freedom that body.dofs sets free");
  }
  bool free_rotation = false;
  for (int k = dynamics::RotationX; k <= dynamics::RotationZ; ++k) {
    free_rotation = free_rotation || dofs[k].mode == DofSettings::Mode::Free;
  }
  if (rotates && free_rotation) {
    fail_key(s.mark, join_path(s.path, "kind"),
             fmt::format("a forced {} together with a free rotation is not supported",
                         yaw ? "yaw" : "pitch"));
  }
  if (yaw && flow_case.freestream.beta_deg != 0.0) {
    fail_key(s.mark, join_path(s.path, "kind"),
             "a forced yaw oscillation is analysed about zero sideslip "
             "(beta = -psi cos(alpha0)): freestream.beta_deg must be 0");
  }
  if (yaw && !(f.amplitude_deg > 0.0)) {
    fail_key(s.mark, join_path(s.path, "amplitude_deg"),
             "a forced yaw needs the yaw amplitude amplitude_deg > 0");
  }
  if (const Entry* periodicity = s.find("periodicity")) {
    read_periodicity(section(*periodicity), flow_case);
  }
}

void CaseReader::read_periodicity(const Section& s, FlowCase& flow_case) const {
  check_keys(s, kPeriodicityKeys);
  dynamics::PeriodicitySettings& p = flow_case.motion.forced.periodicity;
  p.enabled = true;
  read(s, "tolerance", p.tolerance, kPositive);
  read(s, "startup_periods", p.startup_periods, IntRange{0, 1000});
  read(s, "analysis_periods", p.analysis_periods, IntRange{2, 1000});
  if (flow_case.motion.forced.kind == ForcedMotionSettings::Kind::PitchPlunge) {
    fail_key(s.mark, s.path,
             "a periodicity check needs motion.kind pitch, plunge or yaw (a pitch_plunge run is "
             "analysed as a pitch and a plunge run)");
  }
  if (flow_case.time.mode != TimeSettings::Mode::Unsteady) {
    fail_key(s.mark, s.path, "a periodicity check needs time.mode unsteady");
  }
  const double period = 2.0 * std::numbers::pi / dynamics::forced_motion_of(flow_case).omega;
  const int periods = p.startup_periods + p.analysis_periods;
  if (flow_case.time.end_time < periods * period * (1.0 - 1e-9)) {
    fail_key(s.mark, s.path,
             fmt::format("time.end_time {:.6g} is shorter than the {} start-up and {} analysed "
                         "periods ({:.6g}); time.end_time is the longest the run may go on",
                         flow_case.time.end_time, p.startup_periods, p.analysis_periods,
                         periods * period));
  }
}

FlowCase CaseReader::read(const std::string& yaml_text) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::DeepRecursion& e) {
    fail(e.mark, "YAML syntax error: nesting deeper than yaml-cpp allows");
  } catch (const YAML::Exception& e) {
    fail(e.mark, "YAML syntax error: " + e.msg);
  }
  const YAML::Mark first_line;  // line 1, column 1
  if (documents.empty() || documents[0].IsNull()) {
    fail(first_line,
         "empty document: a case file is a map of settings with at least 'mesh' and "
         "'boundaries'");
  }
  // A trailing "---" opens an empty document, which is harmless; a second case is not.
  for (std::size_t i = 1; i < documents.size(); ++i) {
    if (!documents[i].IsNull()) {
      fail(documents[i].Mark(), "a case file holds one YAML document, this is a second one");
    }
  }
  const YAML::Node& root = documents[0];
  const Section top = section(root, "", root.Mark().is_null() ? first_line : root.Mark());
  check_keys(top, kTopKeys);

  FlowCase flow_case;
  flow_case.source = source_;
  const std::string stem = fs::path(source_).stem().string();
  if (!stem.empty()) {
    flow_case.name = stem;
  }
  if (const Entry* name = top.find("name")) {
    flow_case.name = text(*name);
  }
  const Entry* grids = top.find("grids");
  const Entry* mesh_entry = top.find("mesh");
  if (grids && mesh_entry) {
    fail_key(mesh_entry->key_node.Mark(), "mesh",
             "a Chimera case gives its meshes in 'grids', not here");
  }
  if (!mesh_entry && !grids) {
    fail_key(top.mark, "mesh",
             "missing required key: a mesh file or a generator spec such as "
             "\"naca(digits=0012,level=medium)\" (or 'grids' for a Chimera case)");
  }
  if (mesh_entry) {
    flow_case.mesh = mesh(*mesh_entry);
  }
  read(top, "renumber", flow_case.renumber);
  // gas before freestream: the default free-stream pressure is 1/gamma.
  if (const Entry* gas = top.find("gas")) {
    const Section s = section(*gas);
    check_keys(s, kGasKeys);
    read(s, "gamma", flow_case.gas.gamma, kAboveOne);
  }
  const Entry* freestream = top.find("freestream");
  read_freestream(freestream ? section(*freestream) : Section{"freestream", top.mark, {}},
                  flow_case);
  if (const Entry* initial = top.find("initial")) {
    read_initial(section(*initial), flow_case.initial);
  }
  const Entry* boundaries = top.find("boundaries");
  if (grids) {
    if (boundaries) {
      fail_key(boundaries->key_node.Mark(), "boundaries",
               "a Chimera case gives the conditions per grid (grids[i].boundaries)");
    }
    read_grids(*grids, flow_case);
    const Entry* chimera = top.find("chimera");
    if (!chimera) {
      fail_key(top.mark, "chimera",
               "missing required key: how the grids are coupled (interfaces and/or overset)");
    }
    read_chimera(section(*chimera), flow_case);
  } else {
    if (const Entry* chimera = top.find("chimera")) {
      fail_key(chimera->key_node.Mark(), "chimera", "applies only to a case with 'grids'");
    }
    if (!boundaries) {
      fail_key(top.mark, "boundaries",
               "missing required key: a map of patch name to condition, e.g. "
               "'boundaries: {wall: {type: slip_wall}}'");
    }
    read_boundaries(section(*boundaries), flow_case.boundaries);
  }
  if (const Entry* numerics = top.find("numerics")) {
    read_numerics(section(*numerics), flow_case.numerics);
  }
  if (const Entry* time = top.find("time")) {
    const Section time_section = section(*time);
    read_time(time_section, flow_case.time);
    if (grids) {
      // The Chimera time loop couples the grids' defect-correction steps.
      const bool newton = flow_case.time.krylov_iterations > 0;
      for (const std::string_view key : {"krylov_iterations", "cfl_adapt"}) {
        const bool used = key == "cfl_adapt" ? flow_case.time.cfl_adapt : newton;
        if (const Entry* entry = time_section.find(key); entry && used) {
          fail_key(entry->key_node.Mark(), entry->path,
                   "applies only to a single-grid case (a Chimera case uses the defect "
                   "correction and the CFL ramp)");
        }
      }
    }
  }
  if (const Entry* loads = top.find("loads")) {
    read_loads(section(*loads), flow_case);
  }
  if (const Entry* output = top.find("output")) {
    read_output(section(*output), flow_case.output);
  }
  if (const Entry* body = top.find("body")) {
    read_body(section(*body), flow_case);
  }
  if (const Entry* motion = top.find("motion")) {
    read_motion(section(*motion), flow_case);
  }
  return flow_case;
}

// ---------------------------------------------------------------------------------------------
// Writing.

/// \brief A YAML double-quoted string: exact for any bytes, and safe for any name (no
///        plain-scalar pitfalls such as "null", "yes", a leading '*' or an embedded ": ").
std::string yaml_quoted(std::string_view text) {
  std::string result = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      result += '\\';
      result += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      constexpr char kHex[] = "0123456789abcdef";
      result += "\\x";
      result += kHex[byte >> 4];
      result += kHex[byte & 0xf];
    } else {
      result += c;
    }
  }
  return result + "\"";
}

/// \brief A name as a plain scalar when it is an identifier that every YAML reader takes as
///        that string (not a YAML 1.1 boolean or null), double-quoted otherwise.
std::string yaml_string(std::string_view text) {
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  std::string folded(text.size(), ' ');
  std::transform(text.begin(), text.end(), folded.begin(), lower);
  constexpr std::array<std::string_view, 12> kReserved{
      "y", "n", "yes", "no", "true", "false", "on", "off", "null", "inf", "nan", "infinity"};
  const bool identifier =
      !text.empty() &&
      (std::isalpha(static_cast<unsigned char>(text.front())) || text.front() == '_') &&
      std::all_of(text.begin(), text.end(),
                  [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
  const bool reserved = std::find(kReserved.begin(), kReserved.end(), folded) != kReserved.end();
  return identifier && !reserved ? std::string(text) : yaml_quoted(text);
}

std::string format_vector(const std::array<double, 3>& v) {
  return "[" + format_double(v[0]) + ", " + format_double(v[1]) + ", " + format_double(v[2]) + "]";
}

/// \brief Writes "key: value" lines at a fixed indentation.
class YamlWriter {
 public:
  void open(std::string_view key) {
    line(key, "");
    ++depth_;
  }
  void close() { --depth_; }
  void line(std::string_view key, std::string_view value) {
    out_ << std::string(2 * static_cast<std::size_t>(depth_), ' ') << key << ':';
    if (!value.empty()) {
      out_ << ' ' << value;
    }
    out_ << '\n';
  }
  /// \brief One item of a list (a flow-style value).
  void item(std::string_view value) {
    out_ << std::string(2 * static_cast<std::size_t>(depth_), ' ') << "- " << value << '\n';
  }
  void comment(std::string_view text) {
    out_ << std::string(2 * static_cast<std::size_t>(depth_), ' ') << "# " << text << '\n';
  }
  void number(std::string_view key, double value) { line(key, format_double(value)); }
  void integer(std::string_view key, int value) { line(key, std::to_string(value)); }
  void boolean(std::string_view key, bool value) { line(key, value ? "true" : "false"); }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
  int depth_ = 0;
};

void write_state(YamlWriter& out, std::string_view key, const StateSettings& state) {
  out.open(key);
  out.number("density", state.density);
  out.line("velocity", format_vector(state.velocity));
  out.number("pressure", state.pressure);
  out.close();
}

}  // namespace

FlowCase parse_case_text(const std::string& text, const std::string& source) {
  try {
    return CaseReader(source).read(text);
  } catch (const YAML::Exception& e) {
    // Every node access above checks the type first; this is the net for anything missed.
    throw CaseError((source.empty() ? std::string("<case text>") : source) + ": " + e.what());
  }
}

FlowCase parse_case_file(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw CaseError(path + ": cannot read case file: " +
                    (fs::exists(path, error) ? "not a regular file" : "no such file"));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) {
    throw CaseError(path + ": cannot read case file");
  }
  return parse_case_text(text.str(), path);
}

std::string resolved_case_yaml(const FlowCase& c) {
  YamlWriter out;
  out.comment("ReDyn flow case with every setting that applies, defaults filled in" +
              (c.source.empty() ? std::string() : " (from " + yaml_quoted(c.source) + ")"));
  out.line("name", yaml_string(c.name));
  if (c.grids.empty()) {
    out.line("mesh", yaml_quoted(c.mesh));
  }
  out.boolean("renumber", c.renumber);

  out.open("gas");
  out.number("gamma", c.gas.gamma);
  out.close();

  out.open("freestream");
  out.number("mach", c.freestream.mach);
  out.number("alpha_deg", c.freestream.alpha_deg);
  out.number("beta_deg", c.freestream.beta_deg);
  out.number("density", c.freestream.density);
  if (c.freestream.pressure_given) {
    out.number("pressure", c.freestream.pressure);
  } else {
    // A comment, so that the pressure keeps following gamma when the resolved case is edited.
    out.comment("pressure: " + format_double(c.freestream.pressure) + "  (not given: 1/gamma)");
  }
  out.close();

  out.open("initial");
  out.line("type", name_of(kInitialKinds, c.initial.kind));
  if (c.initial.kind == InitialSettings::Kind::Riemann) {
    out.line("axis", name_of(kAxes, c.initial.axis));
    out.number("position", c.initial.position);
    write_state(out, "left", c.initial.left);
    write_state(out, "right", c.initial.right);
  } else if (c.initial.kind == InitialSettings::Kind::IsentropicVortex) {
    out.line("center", format_vector(c.initial.vortex_center));
    out.number("strength", c.initial.vortex_strength);
    out.number("radius", c.initial.vortex_radius);
  } else if (c.initial.kind == InitialSettings::Kind::Solution) {
    out.line("file", yaml_quoted(c.initial.file));
  }
  out.close();

  const auto write_boundaries = [&](const std::map<std::string, BoundarySettings>& boundaries) {
    out.open("boundaries");
    for (const auto& [patch, boundary] : boundaries) {
      out.open(yaml_string(patch));
      out.line("type", name_of(kBoundaryKinds, boundary.kind));
      if (boundary.kind == BoundarySettings::Kind::PressureOutlet) {
        out.number("pressure", boundary.pressure);
      }
      out.close();
    }
    out.close();
  };
  if (c.grids.empty()) {
    write_boundaries(c.boundaries);
  } else {
    // Lists of maps in flow style, one item per line.
    const auto list = [](const std::vector<std::string>& names) {
      std::string text = "[";
      for (const auto& name : names) text += (text.size() > 1 ? ", " : "") + yaml_string(name);
      return text + "]";
    };
    out.open("grids");
    for (const auto& grid : c.grids) {
      std::string boundaries;
      for (const auto& [patch, boundary] : grid.boundaries) {
        boundaries += (boundaries.empty() ? "" : ", ") + yaml_string(patch) +
                      ": {type: " + std::string(name_of(kBoundaryKinds, boundary.kind));
        if (boundary.kind == BoundarySettings::Kind::PressureOutlet) {
          boundaries += ", pressure: " + format_double(boundary.pressure);
        }
        boundaries += "}";
      }
      // A grid bounded only by its interfaces has no `boundaries` (an empty map is an error).
      out.item("{name: " + yaml_string(grid.name) + ", mesh: " + yaml_quoted(grid.mesh) +
               ", motion: " + std::string(name_of(kGridMotions, grid.moves_with_body)) +
               (boundaries.empty() ? std::string() : ", boundaries: {" + boundaries + "}") + "}");
    }
    out.close();
    out.open("chimera");
    if (!c.chimera.interfaces.empty()) {
      out.open("interfaces");
      for (const auto& i : c.chimera.interfaces) {
        out.item("{name: " + yaml_string(i.name) + ", a: {grid: " + yaml_string(i.grid_a) +
                 ", patch: " + yaml_string(i.patch_a) + "}, b: {grid: " + yaml_string(i.grid_b) +
                 ", patch: " + yaml_string(i.patch_b) +
                 "}, coupling: " + std::string(name_of(kInterfaceCouplings, i.coupling)) +
                 ", partner_states: " + std::string(name_of(kPartnerStates, i.partner_states)) +
                 ", gap_tolerance: " + format_double(i.gap_tolerance) +
                 ", normal_opposition: " + format_double(i.min_normal_opposition) + "}");
      }
      out.close();
    }
    if (c.chimera.overset.enabled) {
      const auto& o = c.chimera.overset;
      out.open("overset");
      out.open("grids");
      for (const auto& g : o.grids) {
        out.item("{grid: " + yaml_string(g.grid) + ", wall: " + list(g.wall) +
                 ", outer: " + list(g.outer) + "}");
      }
      out.close();
      out.number("hole_offset", o.hole_offset);
      out.boolean("fringe_donors", o.fringe_donors);
      out.integer("max_walk_steps", o.max_walk_steps);
      out.close();
    }
    out.close();
  }

  out.open("numerics");
  out.line("flux", name_of(kFluxes, c.numerics.flux));
  out.number("entropy_fix", c.numerics.entropy_fix);
  out.number("linear_wave_fix", c.numerics.linear_wave_fix);
  out.integer("order", c.numerics.order);
  out.line("gradient", name_of(kGradients, c.numerics.gradient));
  out.line("limiter", name_of(kLimiters, c.numerics.limiter));
  out.number("venkatakrishnan_k", c.numerics.venkatakrishnan_k);
  out.number("venkatakrishnan_length", c.numerics.venkatakrishnan_length);
  out.boolean("positivity_safeguard", c.numerics.positivity_safeguard);
  out.boolean("a_posteriori_fallback", c.numerics.a_posteriori_fallback);
  out.integer("first_order_steps", c.numerics.first_order_steps);
  out.integer("freeze_limiter_after", c.numerics.freeze_limiter_after);
  out.number("wang_epsilon", c.numerics.wang_epsilon);
  out.line("wall_pressure", name_of(kWallPressures, c.numerics.wall_pressure));
  out.close();

  out.open("time");
  out.line("mode", name_of(kTimeModes, c.time.mode));
  out.line("scheme", name_of(kSteadySchemes, c.time.steady_scheme));
  out.integer("implicit_sweeps", c.time.implicit_sweeps);
  out.line("implicit_jacobian", name_of(kImplicitJacobians, c.time.implicit_jacobian_stored));
  out.integer("krylov_iterations", c.time.krylov_iterations);
  out.number("krylov_tolerance", c.time.krylov_tolerance);
  out.number("max_relative_change", c.time.max_relative_change);
  out.line("relaxation", name_of(kRelaxations, c.time.relaxation));
  out.boolean("local_cfl_adaptation", c.time.local_cfl_adaptation);
  out.number("cfl", c.time.cfl);
  out.number("cfl_start", c.time.cfl_start);
  out.integer("cfl_ramp_steps", c.time.cfl_ramp_steps);
  out.boolean("cfl_adapt", c.time.cfl_adapt);
  out.number("end_time", c.time.end_time);
  out.integer("max_steps", c.time.max_steps);
  out.number("residual_drop_orders", c.time.residual_drop_orders);
  out.number("divergence_orders", c.time.divergence_orders);
  out.number("divergence_growth_factor", c.time.divergence_growth_factor);
  out.number("coefficient_tolerance", c.time.coefficient_tolerance);
  out.integer("coefficient_window", c.time.coefficient_window);
  out.line("unsteady_scheme", name_of(kUnsteadySchemes, c.time.unsteady_scheme));
  out.number("time_step", c.time.time_step);
  out.integer("inner_iterations", c.time.inner_iterations);
  out.number("inner_tolerance", c.time.inner_tolerance);
  out.number("inner_cfl", c.time.inner_cfl);
  out.boolean("inner_extrapolation", c.time.inner_extrapolation);
  out.line("inner_jacobian", name_of(kInnerJacobians, c.time.inner_jacobian_updated));
  out.close();

  out.open("loads");
  std::string patches = "[";
  for (const auto& patch : c.loads.patches) {
    if (patches.size() > 1) {
      patches += ", ";
    }
    patches += yaml_string(patch);
  }
  out.line("patches", patches + "]");
  out.number("reference_area", c.loads.reference_area);
  out.number("reference_length", c.loads.reference_length);
  out.line("moment_point", format_vector(c.loads.moment_point));
  out.close();

  if (c.motion.enabled) {
    const MovingBodySettings& m = c.motion;
    const BodySettings& b = m.body;
    out.open("body");
    out.line("name", yaml_string(b.name));
    out.line("reference_point", format_vector(b.reference_point));
    out.number("mass", b.mass.mass);
    std::string inertia = "[";
    for (int r = 0; r < 3; ++r) inertia += (r ? ", " : "") + format_vector(b.mass.inertia[r]);
    out.line("inertia", inertia + "]");
    out.line("centre_of_mass", format_vector(b.mass.centre_of_mass));
    if (b.pivot_given) out.line("pivot", format_vector(b.pivot));
    out.line("gravity", format_vector(b.gravity));
    out.open("dofs");
    for (std::size_t k = 0; k < kDofNames.size(); ++k) {
      // Prescribed degrees of freedom come from the motion section; written as locked.
      const DofSettings::Mode mode = b.dofs[k].mode == DofSettings::Mode::Free
                                         ? DofSettings::Mode::Free
                                         : DofSettings::Mode::Locked;
      out.line(kDofNames[k], name_of(kDofModes, mode));
    }
    out.close();
    out.open("initial");
    if (b.initial.position_given) out.line("position", format_vector(b.initial.position));
    out.line("euler_deg", format_vector(b.initial.euler_deg));
    out.line("velocity", format_vector(b.initial.velocity));
    out.line("angular_velocity", format_vector(b.initial.angular_velocity));
    out.close();
    out.line("coupling", name_of(kCouplings, m.coupling));
    out.line("attitude", name_of(kAttitudes, b.integrator.attitude));
    if (m.hold) {
      out.open("release");
      out.number("residual_drop_orders", m.hold_residual_drop_orders);
      out.number("coefficient_tolerance", m.hold_coefficient_tolerance);
      out.integer("coefficient_window", m.hold_coefficient_window);
      out.integer("max_steps", m.hold_max_steps);
      out.number("cfl", m.hold_cfl);
      out.close();
    }
    out.close();
    if (m.forced_given) {
      const ForcedMotionSettings& f = m.forced;
      out.open("motion");
      out.line("kind", name_of(kForcedKinds, f.kind));
      if (f.k_given) {
        out.number("k", f.k);
      } else {
        out.number("omega", f.omega);
      }
      out.number("amplitude_deg", f.amplitude_deg);
      out.number("mean_alpha_deg", f.mean_alpha_deg);
      out.number("phase_deg", f.phase_deg);
      out.number("plunge_amplitude", f.plunge_amplitude);
      out.number("plunge_phase_deg", f.plunge_phase_deg);
      if (f.periodicity.enabled) {
        out.open("periodicity");
        out.number("tolerance", f.periodicity.tolerance);
        out.integer("startup_periods", f.periodicity.startup_periods);
        out.integer("analysis_periods", f.periodicity.analysis_periods);
        out.close();
      }
      out.close();
    }
  }

  out.open("output");
  out.integer("history_interval", c.output.history_interval);
  out.integer("solution_interval", c.output.solution_interval);
  out.boolean("surface", c.output.surface);
  out.line("progress", name_of(kProgress, c.output.progress));
  out.close();
  return out.str();
}

}  // namespace redyn::apps
