#include "apps/sweep_config.hpp"

#include "apps/case_config.hpp"

#include "apps/config_messages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

namespace redyn::apps {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 8> kTopKeys{"name",   "base",         "set",         "axes",
                                                   "points", "steady_start", "oscillation", "run"};
constexpr std::array<std::string_view, 4> kOscillationKeys{"periods", "steps_per_period",
                                                           "skip_periods", "tolerance"};
constexpr std::array<std::string_view, 2> kSteadyStartKeys{"remove", "set"};
constexpr std::array<std::string_view, 2> kRunKeys{"concurrency", "threads_per_case"};

std::string describe(const YAML::Node& node) { return describe_yaml_node(node); }

/// Reads one sweep file, failing with its name and the position of the offending node.
class SweepReader {
 public:
  explicit SweepReader(std::string source) : m_source(std::move(source)) {}

  SweepSettings read(const std::string& text);

 private:
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw SweepError(sweep_position(m_source, mark) + ": " + message);
  }
  [[noreturn]] void fail_key(const YAML::Mark& mark, const std::string& path,
                             const std::string& message) const {
    fail(mark, "key '" + path + "': " + message);
  }
  /// Where a value is shown: at the value, or at its key when it is empty (`key:`).
  static YAML::Mark mark_of(const YAML::Node& key, const YAML::Node& value) {
    return value.IsNull() || value.Mark().is_null() ? key.Mark() : value.Mark();
  }

  /// Entries of a map (null counts as empty), checked for plain and unique keys and, when
  /// `allowed` is given, for unknown ones.
  std::vector<std::pair<YAML::Node, YAML::Node>> entries(
      const YAML::Node& map, const std::string& path, const YAML::Mark& mark,
      const std::vector<std::string_view>* allowed) const;
  SweepValue value(const YAML::Node& node, const YAML::Mark& mark, const std::string& path) const;
  std::size_t parameter(SweepSettings& s, const YAML::Node& key, const std::string& path) const;
  std::vector<CaseOverride> overrides(const YAML::Node& map, const std::string& path,
                                      const YAML::Mark& mark) const;
  int count(const YAML::Node& key, const YAML::Node& node, const std::string& path) const;
  double positive_number(const YAML::Node& key, const YAML::Node& node,
                         const std::string& path) const;

  std::string m_source;
};

std::vector<std::pair<YAML::Node, YAML::Node>> SweepReader::entries(
    const YAML::Node& map, const std::string& path, const YAML::Mark& mark,
    const std::vector<std::string_view>* allowed) const {
  std::vector<std::pair<YAML::Node, YAML::Node>> out;
  if (map.IsNull()) return out;
  if (!map.IsMap()) {
    if (path.empty())
      fail(mark, "expected a map of settings at the top level, got " + describe(map));
    fail_key(mark, path, "expected a map, got " + describe(map));
  }
  for (const auto& item : map) {
    const std::string where = path.empty() ? std::string("top level") : "key '" + path + "'";
    if (!item.first.IsScalar()) fail(item.first.Mark(), where + ": expected a plain key");
    const std::string key = item.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    for (const auto& [seen, unused] : out) {
      (void)unused;
      if (seen.Scalar() == key) {
        fail_key(
            item.first.Mark(), full,
            "duplicate key (first given at line " + std::to_string(seen.Mark().line + 1) + ")");
      }
    }
    if (allowed && std::find(allowed->begin(), allowed->end(), key) == allowed->end()) {
      fail_key(
          item.first.Mark(), full,
          "unknown key" + did_you_mean(key, *allowed) + "; keys here: " + join_names(*allowed));
    }
    out.emplace_back(item.first, item.second);
  }
  return out;
}

SweepValue SweepReader::value(const YAML::Node& node, const YAML::Mark& mark,
                              const std::string& path) const {
  const bool scalars =
      node.IsSequence() && node.size() > 0 &&
      std::all_of(node.begin(), node.end(), [](const YAML::Node& n) { return n.IsScalar(); });
  if (!node.IsScalar() && !scalars) {
    fail_key(mark, path,
             "a parameter value is a number, a word or a list of numbers (a point), got " +
                 describe(node));
  }
  return SweepValue{node, mark};
}

std::size_t SweepReader::parameter(SweepSettings& s, const YAML::Node& key,
                                   const std::string& path) const {
  const std::string name = key.Scalar();
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    if (s.parameters[i].name == name) return i;
  }
  SweepParameter p;
  p.name = name;
  p.mark = key.Mark();
  const auto& aliases = sweep_aliases();
  const auto alias = std::find_if(aliases.begin(), aliases.end(),
                                  [&](const SweepAlias& a) { return a.name == name; });
  if (alias != aliases.end()) {
    p.targets = alias->targets;
  } else if (name.find('.') != std::string::npos && name.front() != '.' && name.back() != '.' &&
             name.find("..") == std::string::npos) {
    p.targets = {SweepTarget{name, false}};
  } else {
    std::vector<std::string> names;
    for (const auto& a : aliases) names.push_back(a.name);
    fail_key(key.Mark(), path,
             "unknown axis '" + name + "'" + did_you_mean(name, names) + "; axes are " +
                 join_names(names) + ", or a dotted case key such as freestream.mach");
  }
  s.parameters.push_back(std::move(p));
  return s.parameters.size() - 1;
}

std::vector<CaseOverride> SweepReader::overrides(const YAML::Node& map, const std::string& path,
                                                 const YAML::Mark& mark) const {
  std::vector<CaseOverride> out;
  for (const auto& [key, node] : entries(map, path, mark, nullptr)) {
    const std::string origin = path + "." + key.Scalar();
    if (node.IsNull()) fail_key(key.Mark(), origin, "an override needs a value");
    out.push_back(CaseOverride{key.Scalar(), SweepValue{node, mark_of(key, node)}, origin});
  }
  return out;
}

double SweepReader::positive_number(const YAML::Node& key, const YAML::Node& node,
                                    const std::string& path) const {
  const YAML::Mark mark = mark_of(key, node);
  if (!node.IsScalar()) fail_key(mark, path, "expected a number > 0, got " + describe(node));
  try {
    std::size_t used = 0;
    const double x = std::stod(node.Scalar(), &used);
    if (used == node.Scalar().size() && x > 0.0 && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  fail_key(mark, path, "expected a number > 0, got '" + node.Scalar() + "'");
}

int SweepReader::count(const YAML::Node& key, const YAML::Node& node,
                       const std::string& path) const {
  const YAML::Mark mark = mark_of(key, node);
  if (!node.IsScalar()) fail_key(mark, path, "expected a whole number >= 0, got " + describe(node));
  try {
    std::size_t used = 0;
    const int n = std::stoi(node.Scalar(), &used);
    if (used == node.Scalar().size() && n >= 0) return n;
  } catch (const std::exception&) {
  }
  fail_key(mark, path, "expected a whole number >= 0 (0: automatic), got '" + node.Scalar() + "'");
}

SweepSettings SweepReader::read(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(e.mark, "YAML syntax error: " + e.msg);
  }
  const YAML::Mark first;  // line 1, column 1
  if (root.IsNull())
    fail(first, "empty sweep file: it needs at least 'base' and 'axes' or 'points'");
  const std::vector<std::string_view> top_keys(kTopKeys.begin(), kTopKeys.end());
  SweepSettings s;
  s.source = m_source;
  s.text = text;
  s.name = fs::path(m_source).stem().string();
  std::optional<YAML::Node> base_key;
  for (const auto& [key, node] : entries(root, "", first, &top_keys)) {
    const std::string k = key.Scalar();
    const YAML::Mark mark = mark_of(key, node);
    if (k == "name") {
      if (!node.IsScalar() || node.Scalar().empty()) fail_key(mark, k, "expected a name");
      s.name = node.Scalar();
    } else if (k == "base") {
      if (!node.IsScalar() || node.Scalar().empty()) {
        fail_key(mark, k, "expected the path of the base case file, got " + describe(node));
      }
      base_key = key;
      const fs::path given(node.Scalar());
      const fs::path path = given.is_absolute() ? given : fs::path(m_source).parent_path() / given;
      std::ifstream in(path, std::ios::binary);
      std::ostringstream contents;
      contents << in.rdbuf();
      std::error_code error;
      if (!in || !fs::is_regular_file(path, error)) {
        fail_key(mark, k, "cannot read the base case file '" + path.string() + "'");
      }
      s.base_source = path.lexically_normal().string();
      s.base_text = contents.str();
    } else if (k == "set") {
      s.set = overrides(node, "set", mark);
    } else if (k == "axes") {
      for (const auto& [axis_key, values] : entries(node, "axes", mark, nullptr)) {
        const std::string path = "axes." + axis_key.Scalar();
        const YAML::Mark at = mark_of(axis_key, values);
        if (!values.IsSequence() || values.size() == 0) {
          fail_key(at, path, "expected a non-empty list of values, got " + describe(values));
        }
        SweepAxis axis;
        axis.parameter = parameter(s, axis_key, path);
        for (const auto& v : values) axis.values.push_back(value(v, v.Mark(), path));
        s.axes.push_back(std::move(axis));
      }
    } else if (k == "points") {
      if (!node.IsSequence()) {
        fail_key(mark, k,
                 "expected a list of points (maps of axis to value), got " + describe(node));
      }
      for (std::size_t i = 0; i < node.size(); ++i) {
        const std::string path = "points[" + std::to_string(i) + "]";
        SweepPoint point;
        point.mark = node[i].Mark();
        const auto items = entries(node[i], path, node[i].Mark(), nullptr);
        if (items.empty()) fail_key(node[i].Mark(), path, "an empty point");
        for (const auto& [axis_key, v] : items) {
          const std::string where = path + "." + axis_key.Scalar();
          point.values.emplace_back(parameter(s, axis_key, where),
                                    value(v, mark_of(axis_key, v), where));
        }
        s.points.push_back(std::move(point));
      }
    } else if (k == "steady_start") {
      const std::vector<std::string_view> keys(kSteadyStartKeys.begin(), kSteadyStartKeys.end());
      s.steady_start.enabled = true;
      for (const auto& [sk, sv] : entries(node, k, mark, &keys)) {
        const std::string path = k + "." + sk.Scalar();
        if (sk.Scalar() == "set") {
          s.steady_start.set = overrides(sv, path, mark_of(sk, sv));
        } else {
          if (!sv.IsSequence() && !sv.IsNull()) {
            fail_key(mark_of(sk, sv), path,
                     "expected a list of dotted case keys, got " + describe(sv));
          }
          s.steady_start.remove.clear();
          for (const auto& item : sv) {
            if (!item.IsScalar() || item.Scalar().empty()) {
              fail_key(item.Mark(), path, "expected a dotted case key, got " + describe(item));
            }
            s.steady_start.remove.push_back(item.Scalar());
          }
        }
      }
    } else if (k == "oscillation") {
      const std::vector<std::string_view> keys(kOscillationKeys.begin(), kOscillationKeys.end());
      s.oscillation.enabled = true;
      s.oscillation.mark = mark;
      for (const auto& [ok, ov] : entries(node, k, mark, &keys)) {
        const std::string path = k + "." + ok.Scalar();
        if (ok.Scalar() == "tolerance") {
          s.oscillation.tolerance = positive_number(ok, ov, path);
          continue;
        }
        const int n = count(ok, ov, path);
        if (ok.Scalar() == "skip_periods") {
          s.oscillation.skip_periods = n;
          continue;
        }
        if (n < 1) fail_key(mark_of(ok, ov), path, "must be at least 1");
        (ok.Scalar() == "periods" ? s.oscillation.periods : s.oscillation.steps_per_period) = n;
      }
    } else if (k == "run") {
      const std::vector<std::string_view> keys(kRunKeys.begin(), kRunKeys.end());
      for (const auto& [rk, rv] : entries(node, k, mark, &keys)) {
        const int n = count(rk, rv, k + "." + rk.Scalar());
        (rk.Scalar() == "concurrency" ? s.run.concurrency : s.run.threads_per_case) = n;
      }
    }
  }
  if (!base_key) fail(root.Mark(), "key 'base': missing required key: the case file to sweep");
  if (s.oscillation.enabled && s.oscillation.periods - s.oscillation.skip_periods < 2) {
    fail(s.oscillation.mark,
         "key 'oscillation': periods - skip_periods must be at least 2 (the derivatives need "
         "two periods to check periodicity)");
  }
  if (s.axes.empty() && s.points.empty()) {
    fail(root.Mark(), "no cases: give 'axes' (a full-factorial grid) and/or 'points'");
  }
  // The base case must be valid on its own; its mistakes are shown in its own file.
  parse_case_text(s.base_text, s.base_source);
  s.base = YAML::Load(s.base_text);
  return s;
}

}  // namespace

const std::vector<SweepAlias>& sweep_aliases() {
  static const std::vector<SweepAlias> aliases{
      {"mach", {{"freestream.mach", false}}, "free-stream Mach number"},
      {"alpha",
       {{"freestream.alpha_deg", false}, {"motion.mean_alpha_deg", true}},
       "(mean) angle of attack, degrees; also the motion's mean_alpha_deg when the case has a "
       "motion section"},
      {"beta", {{"freestream.beta_deg", false}}, "sideslip angle, degrees"},
      {"amplitude", {{"motion.amplitude_deg", false}}, "pitch or yaw amplitude, degrees"},
      {"k", {{"motion.k", false}}, "reduced frequency k = omega L_ref / (2 V)"},
      {"omega", {{"motion.omega", false}}, "motion angular frequency"},
      {"plunge_amplitude", {{"motion.plunge_amplitude", false}}, "plunge amplitude"},
      {"pivot",
       {{"body.reference_point", false}, {"loads.moment_point", false}},
       "pitch axis [x, y, z] (also the moment reference point)"},
      {"motion", {{"motion.kind", false}}, "motion type: pitch, plunge, pitch_plunge, yaw"},
      {"mesh", {{"mesh", false}}, "mesh file or generator spec"},
  };
  return aliases;
}

std::string sweep_position(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

SweepSettings parse_sweep_text(const std::string& text, const std::string& source) {
  try {
    return SweepReader(source).read(text);
  } catch (const YAML::Exception& e) {
    throw SweepError(source + ": " + e.what());
  }
}

SweepSettings parse_sweep_file(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw SweepError(path + ": cannot read sweep file: " +
                     (fs::exists(path, error) ? "not a regular file" : "no such file"));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw SweepError(path + ": cannot read sweep file");
  return parse_sweep_text(text.str(), path);
}

}  // namespace redyn::apps
