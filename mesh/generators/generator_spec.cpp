#include "mesh/generators/generator_spec.hpp"

#include "mesh/generators/bodies.hpp"
#include "mesh/generators/polar.hpp"
#include "mesh/generators/structured.hpp"
#include "mesh/generators/sweep.hpp"
#include "mesh/mesh_error.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace redyn::mesh {

namespace {

// ---------------------------------------------------------------------------------------------
// Parameter tables: the single description used for validation, defaults and --help.

enum class Kind { Integer, Real, Boolean, Choice, Digits, Spec };

constexpr double unbounded = std::numeric_limits<double>::infinity();

struct ParameterInfo {
  std::string_view name;
  Kind kind = Kind::Integer;
  /// Fixed default as text; empty if the generator derives it (then `shown` says how) or the
  /// parameter is required (Spec).
  std::string_view default_value;
  std::string_view shown;  ///< default as shown by describe_generators() when derived
  std::string_view unit;
  double lo = 0.0;  ///< Integer: [lo, hi]; Real: (lo, hi] if lo_open else [lo, hi]
  double hi = 0.0;
  bool lo_open = false;
  std::string_view choices;  ///< Choice: "a|b|c"
};

ParameterInfo integer(std::string_view name, std::string_view default_value, double lo, double hi,
                      std::string_view shown = {}) {
  return {name, Kind::Integer, default_value, shown, {}, lo, hi, false, {}};
}
ParameterInfo real(std::string_view name, std::string_view default_value, std::string_view unit,
                   double lo, double hi, bool lo_open, std::string_view shown = {}) {
  return {name, Kind::Real, default_value, shown, unit, lo, hi, lo_open, {}};
}
ParameterInfo length(std::string_view name, std::string_view default_value,
                     std::string_view unit = "m", std::string_view shown = {}) {
  return real(name, default_value, unit, 0.0, unbounded, true, shown);
}
ParameterInfo coordinate(std::string_view name, std::string_view default_value) {
  return real(name, default_value, "m", -unbounded, unbounded, false);
}
ParameterInfo boolean(std::string_view name, std::string_view default_value) {
  return {name, Kind::Boolean, default_value, {}, {}, 0.0, 0.0, false, "true|false"};
}
ParameterInfo choice(std::string_view name, std::string_view default_value,
                     std::string_view choices) {
  return {name, Kind::Choice, default_value, {}, {}, 0.0, 0.0, false, choices};
}

constexpr double max_count = 100000;
constexpr double max_cells = 5e7;

struct GeneratorInfo {
  std::string_view name;
  std::string_view summary;
  std::string_view patches;
  std::vector<ParameterInfo> parameters;
};

void append_ogrid_parameters(std::vector<ParameterInfo>& p, std::string_view height_unit) {
  p.push_back(choice("level", "coarse", "coarse|medium|fine"));
  p.push_back(integer("surface_cells", "", 8, max_count, "<level>"));
  p.push_back(integer("normal_cells", "", 2, max_count, "<level>"));
  p.push_back(integer("quad_layers", "", 0, max_count, "<level>"));
  p.push_back(length("first_cell_height", "", height_unit, "<level>"));
  p.push_back(real("growth_ratio", "", "", 1.0, 3.0, false, "<level>"));
  p.push_back(real("farfield_center_x", "", "m", -unbounded, unbounded, false, "<generator>"));
  p.push_back(real("farfield_center_y", "", "m", -unbounded, unbounded, false, "<generator>"));
}

std::vector<ParameterInfo> capsule_parameters(bool with_half) {
  std::vector<ParameterInfo> p;
  if (with_half) {
    p.push_back(boolean("half", "false"));
  }
  p.push_back(length("diameter", "2.2"));
  p.push_back(length("nose_radius", "", "m", "1.016*diameter"));
  p.push_back(length("shoulder_radius", "", "m", "0.05*diameter"));
  p.push_back(real("cone_half_angle", "7", "deg", 0.0, 60.0, false));
  p.push_back(length("length", "", "m", "0.955*diameter"));
  p.push_back(real("back_radius", "", "m", 0.0, unbounded, false, "0.909*diameter"));
  p.push_back(real("back_corner_radius", "", "m", 0.0, unbounded, false, "0.045*diameter"));
  p.push_back(length("farfield_radius", "", "m", "20*diameter"));
  append_ogrid_parameters(p, "m");
  return p;
}

const std::vector<GeneratorInfo>& generator_table() {
  static const std::vector<GeneratorInfo> table = [] {
    std::vector<GeneratorInfo> t;
    {
      std::vector<ParameterInfo> p{{"digits", Kind::Digits, "0012", {}, {}, 0, 0, false, {}},
                                   length("farfield_radius", "30", "chord")};
      append_ogrid_parameters(p, "chord");
      t.push_back({"naca",
                   "NACA 4-digit airfoil (chord 1, leading edge at the origin, closed trailing "
                   "edge), hybrid O-grid; levels 144x36 / 288x72 / 576x144 cells",
                   "wall, farfield", std::move(p)});
    }
    {
      std::vector<ParameterInfo> p{length("radius", "0.5"), boolean("half", "false"),
                                   boolean("forebody", "false"), length("farfield_radius", "20")};
      append_ogrid_parameters(p, "m");
      t.push_back({"cylinder",
                   "circle about the origin in a circular far field, hybrid O-grid; half=true: "
                   "y >= 0 half for revolution (a sphere); forebody=true: the front half x <= 0 "
                   "with an outflow plane x = 0 (blunt body in a supersonic stream); levels "
                   "128x32 / 256x64 / 512x128",
                   "wall, farfield (+ axis if half, + outflow if forebody)", std::move(p)});
    }
    t.push_back({"capsule",
                 "Soyuz-like capsule section (x along the axis, nose at x = 0), hybrid O-grid; "
                 "half=true: y >= 0 half section for revolution; levels 160x40 / 320x80 / "
                 "640x160 (full section)",
                 "wall, farfield (+ axis if half)", capsule_parameters(true)});
    {
      std::vector<ParameterInfo> p = capsule_parameters(false);
      p.push_back(integer("segments", "32", 3, max_count));
      t.push_back({"capsule3d", "3-D capsule: the half capsule section revolved about the x-axis",
                   "wall, farfield", std::move(p)});
    }
    t.push_back({"ramp",
                 "2-D channel over a compression ramp (wedge), lower wall y = 0 then rising at "
                 "angle from ramp_start; type=mixed: quads in the wall-side half, triangles above",
                 "inflow, outflow, wall, symmetry",
                 {length("length", "1"), length("height", "0.6"), length("ramp_start", "0.5"),
                  real("angle", "40", "deg", 0.0, 89.0, false), integer("nx", "96", 2, max_count),
                  integer("ny", "48", 1, max_count), choice("type", "quad", "quad|tri|mixed"),
                  real("growth_ratio", "1", "", 0.0, 10.0, true),
                  real("x_begin", "0", "m", 0.0, unbounded, false),
                  real("x_end", "", "m", 0.0, unbounded, true, "length")}});
    t.push_back({"rectangle",
                 "rectangle [x0,x1]x[y0,y1] with nx*ny cells; type=tri: checkerboard diagonals, "
                 "mixed: checkerboard of quads and triangle pairs",
                 "xmin, xmax, ymin, ymax",
                 {coordinate("x0", "0"), coordinate("x1", "1"), coordinate("y0", "0"),
                  coordinate("y1", "1"), integer("nx", "10", 1, max_count),
                  integer("ny", "10", 1, max_count), choice("type", "quad", "quad|tri|mixed")}});
    t.push_back({"disc",
                 "disc about the origin: a square core blended into the circle over `rings` "
                 "layers, then outer_rings polar layers to outer_radius (0: none); all quads; "
                 "its circles are annulus(...)'s, bit for bit",
                 "farfield",
                 {length("radius", "1"), integer("surface_cells", "64", 8, max_count),
                  integer("rings", "8", 1, max_count), real("core", "0.5", "", 0.0, 0.9, true),
                  real("outer_radius", "0", "m", 0.0, unbounded, false),
                  integer("outer_rings", "0", 0, max_count)}});
    t.push_back(
        {"annulus",
         "annulus inner_radius < r < outer_radius about the origin, rings polar layers of "
         "surface_cells quads",
         "inner, outer",
         {length("inner_radius", "0.5"), length("outer_radius", "1"),
          integer("surface_cells", "64", 3, max_count), integer("rings", "8", 1, max_count)}});
    t.push_back(
        {"box",
         "box [x0,x1]x[y0,y1]x[z0,z1] with nx*ny*nz cells; prism: 2 per cell, tet: Kuhn 6 "
         "per cell, pyramid: 6 per cell around a centre node, mixed (nz >= 3): hex, "
         "pyramid+tet, tet and prism z-layers",
         "xmin, xmax, ymin, ymax, zmin, zmax",
         {coordinate("x0", "0"), coordinate("x1", "1"), coordinate("y0", "0"),
          coordinate("y1", "1"), coordinate("z0", "0"), coordinate("z1", "1"),
          integer("nx", "8", 1, max_count), integer("ny", "8", 1, max_count),
          integer("nz", "8", 1, max_count), choice("type", "hex", "hex|prism|tet|pyramid|mixed")}});
    t.push_back({"extrude",
                 "a 2-D generator's zone extruded along z: tri -> prism, quad -> hex",
                 "the 2-D patches + zmin, zmax (or symmetry)",
                 {{"of", Kind::Spec, {}, "<2-D spec>", {}, 0, 0, false, {}},
                  integer("nz", "4", 1, max_count),
                  length("thickness", "1"),
                  choice("z_patches", "zmin_zmax", "zmin_zmax|symmetry")}});
    t.push_back({"translate",
                 "a generator's zone moved by (dx, dy, dz) (e.g. a Chimera background grid "
                 "around a pivot)",
                 "the patches of `of`",
                 {{"of", Kind::Spec, {}, "<spec>", {}, 0, 0, false, {}},
                  coordinate("dx", "0"),
                  coordinate("dy", "0"),
                  coordinate("dz", "0")}});
    t.push_back({"revolve",
                 "a 2-D half-section (y >= 0) revolved about the x-axis; axis nodes shared, "
                 "pyramids/tets/prisms at the axis",
                 "the 2-D patches except axis (+ symmetry for a sector)",
                 {{"of", Kind::Spec, {}, "<2-D half spec>", {}, 0, 0, false, {}},
                  integer("segments", "32", 1, max_count),
                  real("sector_deg", "360", "deg", 0.0, 360.0, true)}});
    return t;
  }();
  return table;
}

const GeneratorInfo* find_generator(std::string_view name) {
  for (const auto& g : generator_table()) {
    if (g.name == name) {
      return &g;
    }
  }
  return nullptr;
}

std::string generator_names() {
  std::string names;
  for (const auto& g : generator_table()) {
    names += (names.empty() ? "" : ", ") + std::string(g.name);
  }
  return names;
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// "an integer in [1, 100000]", "a number > 0", "one of quad|tri|mixed", ...
std::string expectation(const ParameterInfo& p) {
  switch (p.kind) {
    case Kind::Integer:
      return "an integer in [" + format_number(p.lo) + ", " + format_number(p.hi) + "]";
    case Kind::Real: {
      const std::string unit = p.unit.empty() ? "" : " " + std::string(p.unit);
      if (p.hi == unbounded) {
        if (p.lo == -unbounded) {
          return "a finite number" + unit;
        }
        return std::string("a number ") + (p.lo_open ? "> " : ">= ") + format_number(p.lo) + unit;
      }
      return "a number in " + std::string(p.lo_open ? "(" : "[") + format_number(p.lo) + ", " +
             format_number(p.hi) + "]" + unit;
    }
    case Kind::Boolean:
    case Kind::Choice:
      return "one of " + std::string(p.choices);
    case Kind::Digits:
      return "4 digits MPTT (thickness TT >= 01, P >= 1 if camber M > 0; e.g. 0012, 2412)";
    case Kind::Spec:
      return "a 2-D generator spec, e.g. rectangle(nx=4)";
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Parser.

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  GeneratorSpec parse_spec() {
    skip_space();
    GeneratorSpec spec;
    spec.name = token("a generator name");
    skip_space();
    if (peek() != '(') {
      return spec;
    }
    ++pos_;
    skip_space();
    if (peek() == ')') {
      ++pos_;
      return spec;
    }
    for (;;) {
      skip_space();
      const std::size_t key_column = pos_;
      std::string key = token("a parameter name");
      for (char c : key) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
          fail(key_column, "parameter name '" + key + "' must be letters, digits or '_'");
        }
      }
      skip_space();
      if (peek() != '=') {
        fail(pos_, "expected '=' after parameter '" + key + "'");
      }
      ++pos_;
      skip_space();
      const std::size_t value_column = pos_;
      std::string value = token("a value for parameter '" + key + "'");
      skip_space();
      if (peek() == '(') {
        pos_ = value_column;
        value = to_string(parse_spec());
        skip_space();
      }
      if (spec.parameters.count(key) != 0) {
        fail(key_column, "parameter '" + key + "' repeated");
      }
      spec.parameters.emplace(std::move(key), std::move(value));
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ')') {
        ++pos_;
        return spec;
      }
      fail(pos_, at_end() ? "missing ')'" : "expected ',' or ')'");
    }
  }

  void expect_end() {
    skip_space();
    if (!at_end()) {
      fail(pos_, "unexpected '" + std::string(text_.substr(pos_)) + "'");
    }
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      ++pos_;
    }
  }
  static bool is_delimiter(char c) {
    return c == '(' || c == ')' || c == ',' || c == '=' ||
           std::isspace(static_cast<unsigned char>(c));
  }
  std::string token(const std::string& what) {
    const std::size_t begin = pos_;
    while (!at_end() && !is_delimiter(text_[pos_])) {
      ++pos_;
    }
    if (pos_ == begin) {
      fail(begin,
           "expected " + what + (at_end() ? "" : " before '" + std::string(1, text_[begin]) + "'"));
    }
    return std::string(text_.substr(begin, pos_ - begin));
  }
  [[noreturn]] void fail(std::size_t position, const std::string& message) const {
    throw MeshError(source_, "column " + std::to_string(position + 1) + ": " + message);
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

std::string trimmed(std::string_view text) {
  std::size_t b = 0;
  std::size_t e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) {
    ++b;
  }
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) {
    --e;
  }
  return std::string(text.substr(b, e - b));
}

// ---------------------------------------------------------------------------------------------
// Validated arguments of one generator call.

class Arguments {
 public:
  Arguments(const GeneratorSpec& spec, const GeneratorInfo& info, const std::string& source)
      : spec_(spec), info_(info), source_(source) {
    for (const auto& [key, value] : spec.parameters) {
      const ParameterInfo* p = find(key);
      if (p == nullptr) {
        std::string known;
        for (const auto& q : info.parameters) {
          known += (known.empty() ? "" : ", ") + std::string(q.name);
        }
        std::string message(info.name);
        message.append(": unknown parameter '").append(key).append("' (parameters: ");
        throw MeshError(source, message.append(known).append(")"));
      }
      check(*p, value);
    }
    for (const auto& p : info.parameters) {
      if (p.kind == Kind::Spec && spec.parameters.count(std::string(p.name)) == 0) {
        fail(p.name, "missing; expected " + expectation(p));
      }
    }
  }

  bool given(std::string_view name) const { return spec_.parameters.count(std::string(name)) != 0; }
  std::string text(std::string_view name) const {
    const auto it = spec_.parameters.find(std::string(name));
    return it != spec_.parameters.end() ? it->second : std::string(lookup(name).default_value);
  }
  int integer(std::string_view name) const { return static_cast<int>(*parse_integer(text(name))); }
  double real(std::string_view name) const { return *parse_real(text(name)); }
  bool boolean(std::string_view name) const { return text(name) == "true"; }
  std::optional<int> given_integer(std::string_view name) const {
    if (!given(name)) {
      return std::nullopt;
    }
    return integer(name);
  }
  std::optional<double> given_real(std::string_view name) const {
    if (!given(name)) {
      return std::nullopt;
    }
    return real(name);
  }
  [[noreturn]] void fail(std::string_view name, const std::string& message) const {
    throw MeshError(
        source_, std::string(info_.name) + ": parameter '" + std::string(name) + "': " + message);
  }
  /// Throws "expected <what>, got '<value>'" for parameter `name`.
  [[noreturn]] void reject(std::string_view name, const std::string& what) const {
    fail(name, "expected " + what + ", got '" + text(name) + "'");
  }

 private:
  static std::optional<long long> parse_integer(const std::string& s) {
    long long v = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (error != std::errc() || end != s.data() + s.size()) {
      return std::nullopt;
    }
    return v;
  }
  static std::optional<double> parse_real(const std::string& s) {
    double v = 0.0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (error != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
      return std::nullopt;
    }
    return v;
  }
  const ParameterInfo* find(std::string_view name) const {
    for (const auto& p : info_.parameters) {
      if (p.name == name) {
        return &p;
      }
    }
    return nullptr;
  }
  const ParameterInfo& lookup(std::string_view name) const { return *find(name); }

  void check(const ParameterInfo& p, const std::string& value) const {
    bool ok = true;
    switch (p.kind) {
      case Kind::Integer: {
        const auto v = parse_integer(value);
        ok = v && *v >= p.lo && *v <= p.hi;
        break;
      }
      case Kind::Real: {
        const auto v = parse_real(value);
        ok = v && (p.lo_open ? *v > p.lo : *v >= p.lo) && *v <= p.hi;
        break;
      }
      case Kind::Boolean:
      case Kind::Choice: {
        ok = false;
        std::string_view rest = p.choices;
        while (!rest.empty()) {
          const std::size_t bar = rest.find('|');
          if (rest.substr(0, bar) == value) {
            ok = true;
          }
          rest = bar == std::string_view::npos ? std::string_view{} : rest.substr(bar + 1);
        }
        break;
      }
      case Kind::Digits:
        try {
          naca4_section(value, 8);
        } catch (const MeshError&) {
          ok = false;
        }
        break;
      case Kind::Spec:
        break;
    }
    if (!ok) {
      fail(p.name, "expected " + expectation(p) + ", got '" + value + "'");
    }
  }

  const GeneratorSpec& spec_;
  const GeneratorInfo& info_;
  const std::string& source_;
};

// ---------------------------------------------------------------------------------------------
// Generator calls.

void require_cells(const Arguments& args, std::string_view parameter, double cells) {
  if (cells > max_cells) {
    args.fail(parameter, "the mesh would have " + format_number(cells) + " cells, more than " +
                             format_number(max_cells));
  }
}

OGridResolution ogrid_resolution(const Arguments& args, OGridResolution r) {
  if (const auto v = args.given_integer("surface_cells")) {
    if (*v % 2 != 0) {
      args.reject("surface_cells", "an even integer in [8, 100000]");
    }
    r.surface_cells = *v;
  }
  if (const auto v = args.given_integer("normal_cells")) {
    r.ogrid.normal_cells = *v;
  }
  if (const auto v = args.given_integer("quad_layers")) {
    r.ogrid.quad_layers = *v;
  }
  if (const auto v = args.given_real("first_cell_height")) {
    r.ogrid.first_cell_height = *v;
  }
  if (const auto v = args.given_real("growth_ratio")) {
    r.ogrid.growth_ratio = *v;
  }
  const auto cx = args.given_real("farfield_center_x");
  const auto cy = args.given_real("farfield_center_y");
  if (cx || cy) {
    // A Chimera near-body grid whose outer circle is centred on the pivot of its motion.
    const Vec3 old = r.ogrid.centre.value_or(Vec3{0.0, 0.0, 0.0});
    r.ogrid.centre = Vec3{cx.value_or(old.x), cy.value_or(old.y), 0.0};
  }
  if (r.ogrid.quad_layers > r.ogrid.normal_cells) {
    args.fail("quad_layers",
              "expected an integer in [0, normal_cells = " + std::to_string(r.ogrid.normal_cells) +
                  "], got " + std::to_string(r.ogrid.quad_layers));
  }
  require_cells(args, "surface_cells", static_cast<double>(r.surface_cells) * r.ogrid.normal_cells);
  return r;
}

ResolutionLevel level(const Arguments& args) {
  return *resolution_level_from_name(args.text("level"));
}

CapsuleGeometry capsule_geometry(const Arguments& args) {
  CapsuleGeometry g = CapsuleGeometry::soyuz_like(args.real("diameter"));
  if (const auto v = args.given_real("nose_radius")) {
    g.nose_radius = *v;
  }
  if (const auto v = args.given_real("shoulder_radius")) {
    g.shoulder_radius = *v;
  }
  g.cone_half_angle_deg = args.real("cone_half_angle");
  if (const auto v = args.given_real("length")) {
    g.length = *v;
  }
  if (const auto v = args.given_real("back_radius")) {
    g.back_radius = *v;
  }
  if (const auto v = args.given_real("back_corner_radius")) {
    g.back_corner_radius = *v;
  }
  return g;
}

Zone generate_zone(const GeneratorSpec& spec, const std::string& source);

Zone run(const GeneratorInfo& info, const Arguments& args, const std::string& source) {
  const std::string_view name = info.name;
  if (name == "naca") {
    const OGridResolution r =
        ogrid_resolution(args, naca_resolution(level(args), args.real("farfield_radius")));
    return generate_naca(args.text("digits"), r);
  }
  if (name == "cylinder") {
    const double radius = args.real("radius");
    const OGridResolution r = ogrid_resolution(
        args, cylinder_resolution(level(args), radius, args.real("farfield_radius")));
    if (args.boolean("forebody")) {
      if (args.boolean("half")) args.reject("forebody", "false with half=true");
      return generate_cylinder_forebody(radius, r);
    }
    return generate_cylinder(radius, args.boolean("half"), r);
  }
  if (name == "capsule" || name == "capsule3d") {
    const CapsuleGeometry g = capsule_geometry(args);
    const double farfield = args.given_real("farfield_radius").value_or(20.0 * g.diameter);
    const OGridResolution r = ogrid_resolution(args, capsule_resolution(level(args), g, farfield));
    if (name == "capsule") {
      return generate_capsule(g, args.boolean("half"), r);
    }
    const int segments = args.integer("segments");
    require_cells(args, "segments", 0.5 * r.surface_cells * r.ogrid.normal_cells * 2.0 * segments);
    return generate_capsule3d(g, r, segments);
  }
  if (name == "ramp") {
    RampParameters p;
    p.length = args.real("length");
    p.height = args.real("height");
    p.ramp_start = args.real("ramp_start");
    p.angle_deg = args.real("angle");
    p.nx = args.integer("nx");
    p.ny = args.integer("ny");
    p.type = *cell_type_2d_from_name(args.text("type"));
    p.growth_ratio = args.real("growth_ratio");
    p.x_begin = args.real("x_begin");
    p.x_end = args.given_real("x_end").value_or(-1.0);
    require_cells(args, "nx", static_cast<double>(p.nx) * p.ny);
    return generate_ramp(p);
  }
  if (name == "rectangle") {
    RectangleParameters p;
    p.x0 = args.real("x0");
    p.x1 = args.real("x1");
    p.y0 = args.real("y0");
    p.y1 = args.real("y1");
    if (!(p.x1 > p.x0)) {
      args.reject("x1", "a number > x0 = " + args.text("x0"));
    }
    if (!(p.y1 > p.y0)) {
      args.reject("y1", "a number > y0 = " + args.text("y0"));
    }
    p.nx = args.integer("nx");
    p.ny = args.integer("ny");
    p.type = *cell_type_2d_from_name(args.text("type"));
    require_cells(args, "nx", static_cast<double>(p.nx) * p.ny);
    return generate_rectangle(p);
  }
  if (name == "disc") {
    DiscParameters p;
    p.radius = args.real("radius");
    p.surface_cells = args.integer("surface_cells");
    if (p.surface_cells % 8 != 0) args.reject("surface_cells", "a multiple of 8");
    p.rings = args.integer("rings");
    p.core = args.real("core");
    p.outer_radius = args.real("outer_radius");
    p.outer_rings = args.integer("outer_rings");
    if (p.outer_rings > 0 && !(p.outer_radius > p.radius)) {
      args.reject("outer_radius", "a number > radius = " + args.text("radius"));
    }
    require_cells(
        args, "surface_cells",
        static_cast<double>(p.surface_cells) * (p.surface_cells / 16 + p.rings + p.outer_rings));
    return generate_disc(p);
  }
  if (name == "annulus") {
    AnnulusParameters p;
    p.inner_radius = args.real("inner_radius");
    p.outer_radius = args.real("outer_radius");
    if (!(p.outer_radius > p.inner_radius)) {
      args.reject("outer_radius", "a number > inner_radius = " + args.text("inner_radius"));
    }
    p.surface_cells = args.integer("surface_cells");
    p.rings = args.integer("rings");
    require_cells(args, "surface_cells", static_cast<double>(p.surface_cells) * p.rings);
    return generate_annulus(p);
  }
  if (name == "box") {
    BoxParameters p;
    p.x0 = args.real("x0");
    p.x1 = args.real("x1");
    p.y0 = args.real("y0");
    p.y1 = args.real("y1");
    p.z0 = args.real("z0");
    p.z1 = args.real("z1");
    if (!(p.x1 > p.x0)) {
      args.reject("x1", "a number > x0 = " + args.text("x0"));
    }
    if (!(p.y1 > p.y0)) {
      args.reject("y1", "a number > y0 = " + args.text("y0"));
    }
    if (!(p.z1 > p.z0)) {
      args.reject("z1", "a number > z0 = " + args.text("z0"));
    }
    p.nx = args.integer("nx");
    p.ny = args.integer("ny");
    p.nz = args.integer("nz");
    p.type = *cell_type_3d_from_name(args.text("type"));
    if (p.type == CellType3d::Mixed && p.nz < 3) {
      args.reject("nz", "an integer >= 3 for type=mixed");
    }
    require_cells(args, "nx", static_cast<double>(p.nx) * p.ny * p.nz);
    return generate_box(p);
  }
  if (name == "translate") {
    const GeneratorSpec inner = parse_generator_spec(args.text("of"));
    if (find_generator(inner.name) == nullptr) {
      args.reject("of", "a generator spec");
    }
    Zone zone = generate_zone(inner, source);
    const Vec3 shift{args.real("dx"), args.real("dy"), args.real("dz")};
    if (zone.dimension == 2 && shift.z != 0.0) {
      args.reject("dz", "0 for a 2-D zone");
    }
    for (Vec3& x : zone.coordinates) x = x + shift;
    return zone;
  }
  if (name == "extrude" || name == "revolve") {
    const GeneratorSpec inner = parse_generator_spec(args.text("of"));
    const GeneratorInfo* inner_info = find_generator(inner.name);
    if (inner_info == nullptr) {
      args.reject("of", "a 2-D generator spec (rectangle, ramp, naca, cylinder, capsule)");
    }
    const Zone section = generate_zone(inner, source);
    if (section.dimension != 2) {
      args.reject("of", "a 2-D generator spec (rectangle, ramp, naca, cylinder, capsule)");
    }
    if (name == "extrude") {
      ExtrudeParameters p;
      p.layers = args.integer("nz");
      p.thickness = args.real("thickness");
      p.symmetry_planes = args.text("z_patches") == "symmetry";
      require_cells(args, "nz", static_cast<double>(section.element_count()) * p.layers);
      return extrude(section, p);
    }
    RevolveParameters p;
    p.segments = args.integer("segments");
    p.sector_deg = args.real("sector_deg");
    if (p.sector_deg == 360.0 && p.segments < 3) {
      args.reject("segments", "an integer >= 3 for a full revolution");
    }
    if (p.sector_deg / p.segments >= 180.0) {
      args.reject("segments", "segments of less than 180 degrees (> sector_deg / 180)");
    }
    for (const Vec3& x : section.coordinates) {
      if (x.y < -1e-9) {
        args.reject("of",
                    "a half-section with y >= 0 (e.g. capsule(half=true), "
                    "cylinder(half=true), rectangle with y0 >= 0)");
      }
    }
    require_cells(args, "segments", 2.0 * section.element_count() * p.segments);
    return revolve(section, p);
  }
  throw MeshError(source, "generator '" + std::string(name) + "' has no implementation");
}

Zone generate_zone(const GeneratorSpec& spec, const std::string& source) {
  const GeneratorInfo* info = find_generator(spec.name);
  if (info == nullptr) {
    throw MeshError(
        source, "unknown generator '" + spec.name + "' (generators: " + generator_names() + ")");
  }
  const Arguments args(spec, *info, source);
  try {
    return run(*info, args, source);
  } catch (const MeshError& e) {
    const std::string what = e.what();
    // Messages that already name the spec text pass through; generator errors get it prefixed.
    if (what.rfind(source + ": ", 0) == 0) {
      throw;
    }
    throw MeshError(source, what);
  }
}

}  // namespace

GeneratorSpec parse_generator_spec(std::string_view text) {
  const std::string source = trimmed(text);
  Parser parser(text, source);
  GeneratorSpec spec = parser.parse_spec();
  parser.expect_end();
  return spec;
}

std::string to_string(const GeneratorSpec& spec) {
  if (spec.parameters.empty()) {
    return spec.name;
  }
  std::string text = spec.name + "(";
  bool first = true;
  for (const auto& [key, value] : spec.parameters) {
    text.append(first ? "" : ",").append(key).append("=").append(value);
    first = false;
  }
  return text + ")";
}

bool is_generator_name(std::string_view name) { return find_generator(name) != nullptr; }

Mesh generate_mesh(const GeneratorSpec& spec) {
  Mesh mesh;
  mesh.source = to_string(spec);
  mesh.zones.push_back(generate_zone(spec, mesh.source));
  return mesh;
}

Mesh generate_mesh(std::string_view text) {
  const GeneratorSpec spec = parse_generator_spec(text);
  Mesh mesh;
  mesh.source = trimmed(text);
  mesh.zones.push_back(generate_zone(spec, mesh.source));
  return mesh;
}

std::string describe_generators() {
  // Appends only: GCC 12 reports a false -Wrestrict for "literal" + std::string at -O3.
  std::string out;
  for (const auto& g : generator_table()) {
    out.append("  ").append(g.name).append("(");
    bool first = true;
    for (const auto& p : g.parameters) {
      out.append(first ? "" : ", ").append(p.name).append("=");
      first = false;
      out.append(p.default_value.empty() ? p.shown : p.default_value);
      if (!p.unit.empty()) {
        out.append(" ").append(p.unit);
      }
      if (p.kind == Kind::Choice) {
        out.append(" {").append(p.choices).append("}");
      }
    }
    out.append("): ").append(g.summary).append(". Patches: ").append(g.patches).append(".\n");
  }
  return out;
}

}  // namespace redyn::mesh
