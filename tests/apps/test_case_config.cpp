// Case files: parsing into FlowCase, defaults, the resolved-case round trip, and one message per
// kind of mistake with its key, line and wording.
#include "apps/case_config.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using redyn::apps::CaseError;
using redyn::apps::parse_case_file;
using redyn::apps::parse_case_text;
using redyn::apps::resolved_case_yaml;
using redyn::dynamics::BoundarySettings;
using redyn::dynamics::FlowCase;
using redyn::dynamics::InitialSettings;
using redyn::dynamics::NumericsSettings;
using redyn::dynamics::OutputSettings;
using redyn::dynamics::TimeSettings;

// Every key of the schema, none at its default.
const char* const kFullCase = R"yaml(name: naca0012_m08
mesh: "naca(digits=0012,level=medium)"
renumber: false
gas: {gamma: 1.3}
freestream: {mach: 0.8, alpha_deg: 1.25, beta_deg: -0.5, density: 1.2, pressure: 0.75}
initial:
  type: riemann
  axis: y
  position: 0.25
  left: {density: 2, velocity: [0.5, -1], pressure: 3}
  right: {density: 0.125, velocity: [0, 0, 0.25], pressure: 0.1}
boundaries:
  wall: {type: slip_wall}
  farfield: {type: farfield}
  inlet: {type: supersonic_inflow}
  exit: {type: supersonic_outflow}
  outlet: {type: pressure_outlet, pressure: 0.7}
  plane: {type: symmetry}
numerics: {flux: ausm+up, entropy_fix: 0.2, linear_wave_fix: 0.05, order: 1, gradient: least_squares,
           limiter: barth_jespersen, venkatakrishnan_k: 3, positivity_safeguard: false,
           venkatakrishnan_length: 0.25, first_order_steps: 40, freeze_limiter_after: 300,
           wang_epsilon: 0.02, wall_pressure: reflection}
time: {mode: unsteady, cfl: 0.5, cfl_start: 0.1, cfl_ramp_steps: 50, end_time: 0.2,
       max_steps: 500, residual_drop_orders: 6, divergence_orders: 4, coefficient_tolerance: 1e-6,
       coefficient_window: 20, scheme: implicit, implicit_sweeps: 5, max_relative_change: 0.3,
       relaxation: uniform, krylov_iterations: 12, krylov_tolerance: 0.05, cfl_adapt: true}
loads: {patches: [wall, plane], reference_area: 2, reference_length: 0.5,
        moment_point: [0.3, 0.1]}
output: {history_interval: 5, solution_interval: 100, surface: false, progress: never}
)yaml";

const char* const kMinimalCase = "mesh: box\nboundaries: {xmin: {type: farfield}}\n";

/// \brief A fresh folder under the system temporary folder, removed at the end of the test.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static int count = 0;
    path_ = fs::temp_directory_path() /
            ("redyn_case_config_" + std::to_string(getpid()) + "_" + std::to_string(++count));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const fs::path& path() const { return path_; }

  fs::path write(const fs::path& relative, const std::string& text) const {
    fs::path file = path_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }

 private:
  fs::path path_;
};

/// \brief The message of the CaseError that parsing `text` throws ("" when it parses).
std::string error_of(const std::string& text, const std::string& source = "cases/bad.yaml") {
  try {
    parse_case_text(text, source);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

/// \brief Field by field, so that a failure shows which part differs.
void check_same(const FlowCase& a, const FlowCase& b) {
  CHECK(a.name == b.name);
  CHECK(a.source == b.source);
  CHECK(a.mesh == b.mesh);
  CHECK(a.renumber == b.renumber);
  CHECK(a.gas == b.gas);
  CHECK(a.freestream == b.freestream);
  CHECK(a.initial == b.initial);
  CHECK(a.boundaries == b.boundaries);
  CHECK(a.numerics == b.numerics);
  CHECK(a.time == b.time);
  CHECK(a.loads == b.loads);
  CHECK(a.output == b.output);
  CHECK(a.motion == b.motion);
  CHECK(a == b);
}

/// \brief parse(resolved(c)) == c, and resolving again gives the same text.
void check_round_trip(const FlowCase& c) {
  const std::string yaml = resolved_case_yaml(c);
  INFO(yaml);
  const FlowCase again = parse_case_text(yaml, c.source);
  check_same(again, c);
  CHECK(resolved_case_yaml(again) == yaml);
}

}  // namespace

TEST_CASE("A case with every key parses to the expected settings") {
  const FlowCase c = parse_case_text(kFullCase, "cases/naca.yaml");
  CHECK(c.name == "naca0012_m08");
  CHECK(c.source == "cases/naca.yaml");
  CHECK(c.mesh == "naca(digits=0012,level=medium)");
  CHECK_FALSE(c.renumber);
  CHECK(c.gas.gamma == 1.3);
  CHECK(c.freestream.mach == 0.8);
  CHECK(c.freestream.alpha_deg == 1.25);
  CHECK(c.freestream.beta_deg == -0.5);
  CHECK(c.freestream.density == 1.2);
  CHECK(c.freestream.pressure == 0.75);
  CHECK(c.freestream.pressure_given);

  CHECK(c.initial.kind == InitialSettings::Kind::Riemann);
  CHECK(c.initial.axis == 1);
  CHECK(c.initial.position == 0.25);
  CHECK(c.initial.left.density == 2.0);
  CHECK(c.initial.left.velocity == std::array<double, 3>{0.5, -1.0, 0.0});
  CHECK(c.initial.left.pressure == 3.0);
  CHECK(c.initial.right.density == 0.125);
  CHECK(c.initial.right.velocity == std::array<double, 3>{0.0, 0.0, 0.25});
  CHECK(c.initial.right.pressure == 0.1);
  CHECK(c.initial.vortex_center == InitialSettings{}.vortex_center);

  REQUIRE(c.boundaries.size() == 6);
  CHECK(c.boundaries.at("wall").kind == BoundarySettings::Kind::SlipWall);
  CHECK(c.boundaries.at("farfield").kind == BoundarySettings::Kind::Farfield);
  CHECK(c.boundaries.at("inlet").kind == BoundarySettings::Kind::SupersonicInflow);
  CHECK(c.boundaries.at("exit").kind == BoundarySettings::Kind::SupersonicOutflow);
  CHECK(c.boundaries.at("outlet").kind == BoundarySettings::Kind::PressureOutlet);
  CHECK(c.boundaries.at("outlet").pressure == 0.7);
  CHECK(c.boundaries.at("outlet").pressure_given);
  CHECK_FALSE(c.boundaries.at("wall").pressure_given);
  CHECK(c.boundaries.at("plane").kind == BoundarySettings::Kind::Symmetry);

  CHECK(c.numerics.flux == NumericsSettings::Flux::AusmPlusUp);
  CHECK(c.numerics.entropy_fix == 0.2);
  CHECK(c.numerics.linear_wave_fix == 0.05);
  CHECK(c.numerics.order == 1);
  CHECK(c.numerics.gradient == NumericsSettings::Gradient::LeastSquares);
  CHECK(c.numerics.limiter == NumericsSettings::Limiter::BarthJespersen);
  CHECK(c.numerics.venkatakrishnan_k == 3.0);
  CHECK_FALSE(c.numerics.positivity_safeguard);
  CHECK(c.numerics.venkatakrishnan_length == 0.25);
  CHECK(c.numerics.first_order_steps == 40);
  CHECK(c.numerics.freeze_limiter_after == 300);
  CHECK(c.numerics.wang_epsilon == 0.02);
  CHECK(c.numerics.wall_pressure == NumericsSettings::WallPressure::Reflection);

  CHECK(c.time.mode == TimeSettings::Mode::Unsteady);
  CHECK(c.time.cfl == 0.5);
  CHECK(c.time.cfl_start == 0.1);
  CHECK(c.time.cfl_ramp_steps == 50);
  CHECK(c.time.end_time == 0.2);
  CHECK(c.time.max_steps == 500);
  CHECK(c.time.residual_drop_orders == 6.0);
  CHECK(c.time.divergence_orders == 4.0);
  CHECK(c.time.coefficient_tolerance == 1e-6);
  CHECK(c.time.coefficient_window == 20);
  CHECK(c.time.steady_scheme == TimeSettings::SteadyScheme::Implicit);
  CHECK(c.time.implicit_sweeps == 5);
  CHECK(c.time.max_relative_change == 0.3);
  CHECK(c.time.relaxation == TimeSettings::Relaxation::Uniform);
  CHECK(c.time.krylov_iterations == 12);
  CHECK(c.time.krylov_tolerance == 0.05);
  CHECK(c.time.cfl_adapt);

  CHECK(c.loads.patches == std::vector<std::string>{"wall", "plane"});
  CHECK(c.loads.reference_area == 2.0);
  CHECK(c.loads.reference_length == 0.5);
  CHECK(c.loads.moment_point == std::array<double, 3>{0.3, 0.1, 0.0});

  CHECK(c.output.history_interval == 5);
  CHECK(c.output.solution_interval == 100);
  CHECK_FALSE(c.output.surface);
  CHECK(c.output.progress == OutputSettings::Progress::Never);
}

TEST_CASE("Absent keys take the defaults of FlowCase") {
  const FlowCase c = parse_case_text(kMinimalCase, "runs/m08.yaml");
  FlowCase expected;
  expected.name = "m08";  // the file stem
  expected.source = "runs/m08.yaml";
  expected.mesh = "box";
  expected.boundaries["xmin"].kind = BoundarySettings::Kind::Farfield;
  expected.freestream.pressure = 1.0 / 1.4;
  check_same(c, expected);
  CHECK_FALSE(c.freestream.pressure_given);

  SECTION("the free-stream pressure follows gamma unless given") {
    const FlowCase hot = parse_case_text(std::string(kMinimalCase) + "gas: {gamma: 1.25}\n", "a");
    CHECK(hot.freestream.pressure == 1.0 / 1.25);
    CHECK_FALSE(hot.freestream.pressure_given);
  }
  SECTION("empty sections and an initial map without type are all defaults") {
    const FlowCase empty = parse_case_text(
        std::string(kMinimalCase) + "gas:\nnumerics: {}\ntime:\ninitial: {}\nloads:\noutput:\n",
        "runs/m08.yaml");
    check_same(empty, expected);
  }
  SECTION("velocity and points given with two entries have z = 0") {
    const FlowCase vortex = parse_case_text(
        std::string(kMinimalCase) + "initial: {type: isentropic_vortex, center: [1, 2]}\n", "a");
    CHECK(vortex.initial.vortex_center == std::array<double, 3>{1.0, 2.0, 0.0});
    CHECK(vortex.initial.vortex_strength == 5.0);
    CHECK(vortex.initial.vortex_radius == 1.0);
  }
  SECTION("without a source the name is the struct default") {
    CHECK(parse_case_text(kMinimalCase, "").name == "case");
  }
}

TEST_CASE("YAML spellings: signs, exponents, booleans, quoted keys, anchors") {
  const FlowCase c = parse_case_text(std::string(kMinimalCase) +
                                         "freestream: {mach: +1.5e-1, alpha_deg: -2}\n"
                                         "\"renumber\": no\n"
                                         "time: {max_steps: +20, cfl: &c 2.5, cfl_start: *c}\n",
                                     "a.yaml");
  CHECK(c.freestream.mach == 0.15);
  CHECK(c.freestream.alpha_deg == -2.0);
  CHECK_FALSE(c.renumber);
  CHECK(c.time.max_steps == 20);
  CHECK(c.time.cfl_start == 2.5);
}

TEST_CASE("parse(resolved(c)) == c") {
  SECTION("the full case, with every key written") {
    const FlowCase c = parse_case_text(kFullCase, "cases/full.yaml");
    check_round_trip(c);
    const std::string yaml = resolved_case_yaml(c);
    for (const char* key : {"name:",
                            "mesh:",
                            "renumber:",
                            "gas:",
                            "gamma:",
                            "freestream:",
                            "mach:",
                            "alpha_deg:",
                            "beta_deg:",
                            "density:",
                            "pressure:",
                            "initial:",
                            "type: riemann",
                            "axis: y",
                            "position:",
                            "left:",
                            "right:",
                            "velocity: [0.5, -1, 0]",
                            "boundaries:",
                            "numerics:",
                            "flux: ausm+up",
                            "entropy_fix:",
                            "order:",
                            "gradient:",
                            "limiter:",
                            "venkatakrishnan_k:",
                            "positivity_safeguard:",
                            "time:",
                            "mode: unsteady",
                            "cfl:",
                            "cfl_start:",
                            "cfl_ramp_steps:",
                            "end_time:",
                            "max_steps:",
                            "residual_drop_orders:",
                            "divergence_orders: 4",
                            "coefficient_tolerance: 1e-06",
                            "coefficient_window:",
                            "scheme: implicit",
                            "implicit_sweeps: 5",
                            "max_relative_change:",
                            "krylov_iterations: 12",
                            "krylov_tolerance: 0.05",
                            "cfl_adapt: true",
                            "loads:",
                            "patches: [wall, plane]",
                            "reference_area:",
                            "reference_length:",
                            "moment_point: [0.3, 0.1, 0]",
                            "output:",
                            "history_interval:",
                            "solution_interval:",
                            "surface:",
                            "progress: never"}) {
      CHECK_THAT(yaml, Catch::Contains(key));
    }
  }
  SECTION("the minimal case, pressure following gamma") {
    check_round_trip(parse_case_text(kMinimalCase, "cases/minimal.yaml"));
    const FlowCase hot =
        parse_case_text(std::string(kMinimalCase) + "gas: {gamma: 1.1}\n", "cases/hot.yaml");
    const std::string yaml = resolved_case_yaml(hot);
    CHECK(yaml.find("# pressure: ") != std::string::npos);
    check_round_trip(hot);
  }
  SECTION("an isentropic vortex, steady defaults") {
    check_round_trip(parse_case_text(
        std::string(kMinimalCase) +
            "initial: {type: isentropic_vortex, center: [4.5, 5.5, 1], strength: -3, radius: 2}\n"
            "numerics: {flux: hllc, limiter: none, gradient: green_gauss}\n"
            "output: {progress: always}\n",
        "vortex.yaml"));
  }
  SECTION("every limiter name parses to its own limiter and round-trips") {
    const std::pair<const char*, NumericsSettings::Limiter> limiters[] = {
        {"none", NumericsSettings::Limiter::None},
        {"barth_jespersen", NumericsSettings::Limiter::BarthJespersen},
        {"venkatakrishnan", NumericsSettings::Limiter::Venkatakrishnan},
        {"venkatakrishnan_wang", NumericsSettings::Limiter::VenkatakrishnanWang},
        {"van_albada", NumericsSettings::Limiter::VanAlbada}};
    for (const auto& [name, limiter] : limiters) {
      const FlowCase c = parse_case_text(
          std::string(kMinimalCase) + "numerics: {limiter: " + name + "}\n", "limiter.yaml");
      CHECK(c.numerics.limiter == limiter);
      check_round_trip(c);
    }
  }
  SECTION("doubles that need all 17 digits, extremes and awkward names") {
    FlowCase c;
    c.source = "odd\n# \"dir\"/case.yaml";  // echoed in a comment, which must stay one
    c.name = "null";
    c.mesh = "cylinder";
    c.gas.gamma = 1.0 + std::numeric_limits<double>::epsilon();
    c.freestream.mach = 0.1 + 0.2;
    c.freestream.alpha_deg = -1.0 / 3.0;
    c.freestream.beta_deg = std::numeric_limits<double>::denorm_min();
    c.freestream.density = std::numeric_limits<double>::max();
    c.freestream.pressure = 1e-300;
    c.freestream.pressure_given = true;
    c.initial.kind = InitialSettings::Kind::Riemann;
    c.initial.axis = 2;
    c.initial.position = -0.0;
    c.initial.left.velocity = {std::nextafter(1.0, 2.0), -1e22, 123456789.125};
    c.boundaries["yes"].kind = BoundarySettings::Kind::Symmetry;
    c.boundaries["a: b # c"].kind = BoundarySettings::Kind::PressureOutlet;
    c.boundaries["a: b # c"].pressure = 2.0 / 3.0;
    c.boundaries["a: b # c"].pressure_given = true;
    c.boundaries["\"quoted\\ \t\x01 caf\xc3\xa9"].kind = BoundarySettings::Kind::SlipWall;
    c.boundaries["*alias"].kind = BoundarySettings::Kind::Farfield;
    c.loads.patches = {"yes", "*alias"};
    c.loads.moment_point = {0.1, 0.7, -0.3};
    c.time.coefficient_tolerance = 5e-324;
    c.time.max_steps = std::numeric_limits<int>::max();
    check_round_trip(c);
  }
  SECTION("a case built in code with defaults") {
    FlowCase c;
    c.mesh = "naca(digits=2412)";
    c.boundaries["wall"] = {};
    c.time.mode = TimeSettings::Mode::Unsteady;
    c.time.end_time = 10.0;
    check_round_trip(c);
  }
}

TEST_CASE("Relative mesh paths are resolved against the case file's folder") {
  const TemporaryFolder folder;
  const fs::path mesh_file = folder.write("meshes/grid.su2", "NDIME= 2\n");
  const fs::path beside = folder.write("runs/local.cgns", "");
  const std::string boundaries = "boundaries: {wall: {type: slip_wall}}\n";

  SECTION("a path up and down from the case folder") {
    const fs::path case_file =
        folder.write("runs/a.yaml", "mesh: ../meshes/grid.su2\n" + boundaries);
    const FlowCase c = parse_case_file(case_file.string());
    CHECK(c.mesh == fs::absolute(mesh_file).lexically_normal().string());
    CHECK(c.name == "a");
    CHECK(c.source == case_file.string());
    check_round_trip(c);
  }
  SECTION("a file next to the case file, also when the case path is relative") {
    const fs::path case_file = folder.write("runs/b.yaml", "mesh: local.cgns\n" + boundaries);
    const fs::path relative = fs::relative(case_file);
    const FlowCase c = parse_case_file(relative.string());
    CHECK(c.mesh == fs::absolute(beside).lexically_normal().string());
    check_round_trip(c);
  }
  SECTION("an absolute path is kept") {
    const fs::path case_file =
        folder.write("c.yaml", "mesh: \"" + mesh_file.string() + "\"\n" + boundaries);
    CHECK(parse_case_file(case_file.string()).mesh == mesh_file.lexically_normal().string());
  }
  SECTION("a generator spec is kept as written, but a file of that name wins") {
    const fs::path spec_case = folder.write("d.yaml", "mesh: box(nx=4)\n" + boundaries);
    CHECK(parse_case_file(spec_case.string()).mesh == "box(nx=4)");
    const fs::path file_named_like_generator = folder.write("runs/cylinder", "");
    const fs::path case_file = folder.write("runs/e.yaml", "mesh: cylinder\n" + boundaries);
    CHECK(parse_case_file(case_file.string()).mesh ==
          fs::absolute(file_named_like_generator).lexically_normal().string());
  }
  SECTION("a missing file is named with the folder it was looked for in") {
    const fs::path case_file = folder.write("runs/f.yaml", "mesh: nowhere.su2\n" + boundaries);
    const std::string message = error_of("mesh: nowhere.su2\n" + boundaries, case_file.string());
    CHECK_THAT(message,
               Catch::Contains(case_file.string() + ":1:7: key 'mesh': no such mesh file '" +
                               (folder.path() / "runs" / "nowhere.su2").string() + "'"));
    CHECK_THROWS_AS(parse_case_file(case_file.string()), CaseError);
  }
}

TEST_CASE("initial type solution: a file resolved against the case folder") {
  const TemporaryFolder folder;
  const std::string boundaries = "boundaries: {wall: {type: slip_wall}}\n";
  const fs::path case_file = folder.write(
      "runs/restart.yaml", "mesh: box(nx=4)\n" + boundaries +
                               "initial: {type: solution, file: ../steady/solution.cgns}\n");
  const FlowCase c = parse_case_file(case_file.string());
  CHECK(c.initial.kind == InitialSettings::Kind::Solution);
  // Absolute, and not required to exist yet (a sweep's pre-run writes it later).
  CHECK(c.initial.file ==
        fs::absolute(folder.path() / "steady" / "solution.cgns").lexically_normal().string());
  check_round_trip(c);
  CHECK_THAT(resolved_case_yaml(c), Catch::Contains("  type: solution\n  file: \""));
  CHECK_THAT(error_of("mesh: box(nx=4)\n" + boundaries + "initial: {type: solution}\n", "s.yaml"),
             Catch::Contains("key 'initial.file': missing required key"));
  CHECK_THAT(error_of("mesh: box(nx=4)\n" + boundaries + "initial: {file: a.cgns}\n", "s.yaml"),
             Catch::Contains("key 'initial.file': applies only to initial type solution"));
  CHECK_THAT(
      error_of("mesh: box(nx=4)\n" + boundaries + "initial: {type: solution, file: a, radius: 1}\n",
               "s.yaml"),
      Catch::Contains("key 'initial.radius': applies only to initial type isentropic_vortex"));
}

TEST_CASE("Unreadable case files") {
  const TemporaryFolder folder;
  CHECK_THROWS_WITH(parse_case_file((folder.path() / "missing.yaml").string()),
                    Catch::Contains("missing.yaml: cannot read case file: no such file"));
  CHECK_THROWS_WITH(parse_case_file(folder.path().string()),
                    Catch::Contains("cannot read case file: not a regular file"));
  const fs::path empty = folder.write("empty.yaml", "");
  CHECK_THROWS_WITH(parse_case_file(empty.string()),
                    Catch::StartsWith(empty.string() + ":1:1: empty document"));
}

namespace {

/// \brief One bad case: the line its message must name and the words it must contain.
struct BadCase {
  const char* what;
  std::string text;
  int line;  ///< 0: the message has no position
  std::vector<std::string> words;
};

const std::string kMesh = "mesh: box\n";
const std::string kWall = "boundaries: {wall: {type: slip_wall}}\n";
const std::string kValid = kMesh + kWall;  // lines 1 and 2

std::vector<BadCase> bad_cases() {
  return {
      {"unknown top-level key with a suggestion",
       kValid + "meshh: x\n",
       3,
       {"key 'meshh'", "unknown key", "did you mean 'mesh'?",
        "allowed top-level keys: name, mesh,"}},
      {"unknown nested key",
       kValid + "numerics:\n  flux: roe\n  limter: none\n",
       5,
       {"key 'numerics.limter'", "did you mean 'limiter'?",
        "allowed keys in 'numerics': flux, entropy_fix, linear_wave_fix, order"}},
      {"unknown key without a close match",
       kValid + "time: {frobnicate: 1}\n",
       3,
       {"key 'time.frobnicate'", "unknown key; allowed keys in 'time': mode, cfl"}},
      {"unknown key in a Riemann state",
       kValid + "initial:\n  type: riemann\n  left: {densty: 1}\n",
       5,
       {"key 'initial.left.densty'", "did you mean 'density'?"}},
      {"unknown key of a boundary",
       kMesh + "boundaries:\n  wall: {type: slip_wall, kind: x}\n",
       3,
       {"key 'boundaries.wall.kind'", "allowed keys in 'boundaries.wall': type, pressure"}},
      {"misspelt boundary type key",
       kMesh + "boundaries:\n  wall: {typ: slip_wall}\n",
       3,
       {"key 'boundaries.wall.typ'", "did you mean 'type'?"}},
      {"string where a number is expected",
       kValid + "freestream: {mach: fast}\n",
       3,
       {"key 'freestream.mach'", "expected a number, got 'fast'"}},
      {"map where a number is expected",
       kValid + "gas:\n  gamma: {value: 1.4}\n",
       4,
       {"key 'gas.gamma'", "expected a number, got a map"}},
      {"nothing where a number is expected",
       kValid + "gas:\n  gamma:\n",
       4,
       {"key 'gas.gamma'", "expected a number, got nothing"}},
      {"map where a list is expected",
       kValid + "loads: {patches: {wall: 1}}\n",
       3,
       {"key 'loads.patches'", "expected a list of patch names, got a map"}},
      {"list of the wrong length",
       kValid + "initial:\n  type: riemann\n  left: {velocity: [1]}\n",
       5,
       {"key 'initial.left.velocity'", "expected a list of 2 or 3 numbers", "1 entry"}},
      {"list too long",
       kValid + "loads: {moment_point: [0, 0, 0, 1]}\n",
       3,
       {"key 'loads.moment_point'", "2 or 3 numbers", "4 entries"}},
      {"list entry of the wrong type",
       kValid + "initial: {type: isentropic_vortex,\n  center: [1, x]}\n",
       4,
       {"key 'initial.center[1]'", "expected a number, got 'x'"}},
      {"section that is not a map",
       kValid + "numerics: roe\n",
       3,
       {"key 'numerics'", "expected a map, got 'roe'"}},
      {"integer expected",
       kValid + "numerics: {order: 1.5}\n",
       3,
       {"key 'numerics.order'", "expected an integer, got '1.5'"}},
      {"boolean expected",
       kValid + "renumber: maybe\n",
       3,
       {"key 'renumber'", "expected true or false, got 'maybe'"}},
      {"non-finite number",
       kValid + "freestream: {mach: .inf}\n",
       3,
       {"key 'freestream.mach'", "expected a finite number"}},
      {"linear-wave fix >= 1",
       kValid + "numerics: {linear_wave_fix: 1}\n",
       3,
       {"key 'numerics.linear_wave_fix'", "out of range"}},
      {"gamma <= 1",
       kValid + "gas: {gamma: 1}\n",
       3,
       {"key 'gas.gamma'", "out of range: must be > 1, got 1"}},
      {"negative Mach",
       kValid + "freestream: {mach: -0.1}\n",
       3,
       {"key 'freestream.mach'", "must be >= 0"}},
      {"zero density",
       kValid + "freestream: {density: 0}\n",
       3,
       {"key 'freestream.density'", "must be > 0, got 0"}},
      {"negative state pressure",
       kValid + "initial: {type: riemann, right: {pressure: -1}}\n",
       3,
       {"key 'initial.right.pressure'", "must be > 0"}},
      {"zero cfl", kValid + "time: {cfl: 0}\n", 3, {"key 'time.cfl'", "must be > 0"}},
      {"negative cfl_start",
       kValid + "time: {cfl_start: -1}\n",
       3,
       {"key 'time.cfl_start'", "must be >= 0"}},
      {"order 3",
       kValid + "numerics: {order: 3}\n",
       3,
       {"key 'numerics.order'", "must be in [1, 2], got 3"}},
      {"entropy fix 1",
       kValid + "numerics: {entropy_fix: 1}\n",
       3,
       {"key 'numerics.entropy_fix'", "must be in [0, 1), got 1"}},
      {"zero venkatakrishnan_k",
       kValid + "numerics: {venkatakrishnan_k: 0}\n",
       3,
       {"key 'numerics.venkatakrishnan_k'", "must be > 0"}},
      {"negative venkatakrishnan_length",
       kValid + "numerics: {venkatakrishnan_length: -1}\n",
       3,
       {"key 'numerics.venkatakrishnan_length'", "must be >= 0"}},
      {"negative first_order_steps",
       kValid + "numerics: {first_order_steps: -2}\n",
       3,
       {"key 'numerics.first_order_steps'"}},
      {"zero wang_epsilon",
       kValid + "numerics: {limiter: venkatakrishnan_wang, wang_epsilon: 0}\n",
       3,
       {"key 'numerics.wang_epsilon'", "must be > 0"}},
      {"unknown wall_pressure",
       kValid + "numerics: {wall_pressure: mirror}\n",
       3,
       {"key 'numerics.wall_pressure'", "interior", "reflection"}},
      {"fractional freeze_limiter_after",
       kValid + "numerics: {freeze_limiter_after: 1.5}\n",
       3,
       {"key 'numerics.freeze_limiter_after'"}},
      {"zero max_steps",
       kValid + "time: {max_steps: 0}\n",
       3,
       {"key 'time.max_steps'", "must be >= 1"}},
      {"max_steps beyond int",
       kValid + "time: {max_steps: 99999999999}\n",
       3,
       {"key 'time.max_steps'", "out of range: must be <= 2147483647"}},
      {"exponent where an integer is expected",
       kValid + "time: {cfl_ramp_steps: 1e3}\n",
       3,
       {"key 'time.cfl_ramp_steps'", "expected an integer, got '1e3'"}},
      {"unknown steady scheme",
       kValid + "time: {scheme: newton}\n",
       3,
       {"key 'time.scheme'", "multistage, implicit"}},
      {"relative change above one",
       kValid + "time: {max_relative_change: 1.5}\n",
       3,
       {"key 'time.max_relative_change'", "must be in (0, 1], got 1.5"}},
      {"Krylov tolerance of one",
       kValid + "time: {krylov_tolerance: 1}\n",
       3,
       {"key 'time.krylov_tolerance'", "must be in (0, 1), got 1"}},
      {"CFL adaptation not a boolean",
       kValid + "time: {cfl_adapt: 3}\n",
       3,
       {"key 'time.cfl_adapt'", "expected true or false"}},
      {"negative Krylov iterations",
       kValid + "time: {krylov_iterations: -1}\n",
       3,
       {"key 'time.krylov_iterations'", "must be in [0, 200], got -1"}},
      {"zero implicit sweeps",
       kValid + "time: {implicit_sweeps: 0}\n",
       3,
       {"key 'time.implicit_sweeps'", "must be in [1, 100], got 0"}},
      {"zero residual drop",
       kValid + "time: {residual_drop_orders: 0}\n",
       3,
       {"key 'time.residual_drop_orders'", "must be > 0"}},
      {"negative divergence orders",
       kValid + "time: {divergence_orders: -1}\n",
       3,
       {"key 'time.divergence_orders'", "must be > 0"}},
      {"negative interval",
       kValid + "output: {solution_interval: -1}\n",
       3,
       {"key 'output.solution_interval'", "must be >= 0"}},
      {"zero reference area",
       kValid + "loads: {reference_area: 0}\n",
       3,
       {"key 'loads.reference_area'", "must be > 0"}},
      {"negative reference length",
       kValid + "loads: {reference_length: -2}\n",
       3,
       {"key 'loads.reference_length'", "must be > 0"}},
      {"zero vortex radius",
       kValid + "initial: {type: isentropic_vortex, radius: 0}\n",
       3,
       {"key 'initial.radius'", "must be > 0"}},
      {"negative end time",
       kValid + "time: {end_time: -1}\n",
       3,
       {"key 'time.end_time'", "must be >= 0"}},
      {"unsteady without end_time",
       kValid + "time:\n  cfl: 2\n  mode: unsteady\n",
       5,
       {"key 'time.end_time'", "missing required key", "unsteady"}},
      {"unsteady with end_time 0",
       kValid + "time: {mode: unsteady,\n  end_time: 0}\n",
       4,
       {"key 'time.end_time'", "must be > 0 when time.mode is unsteady"}},
      {"bad flux",
       kValid + "numerics: {flux: rusanov}\n",
       3,
       {"key 'numerics.flux'", "unknown value 'rusanov'", "allowed values: roe, hllc, ausm+up"}},
      {"bad boundary type",
       kMesh + "boundaries:\n  wall:\n    type: wall\n",
       4,
       {"key 'boundaries.wall.type'", "unknown value 'wall'",
        "slip_wall, farfield, supersonic_inflow, supersonic_outflow, pressure_outlet, symmetry"}},
      {"bad axis",
       kValid + "initial: {type: riemann, axis: w}\n",
       3,
       {"key 'initial.axis'", "allowed values: x, y, z"}},
      {"bad progress",
       kValid + "output: {progress: sometimes}\n",
       3,
       {"key 'output.progress'", "allowed values: auto, always, never"}},
      {"bad initial type",
       kValid + "initial: {type: shock_tube}\n",
       3,
       {"key 'initial.type'", "allowed values: freestream, riemann, isentropic_vortex"}},
      {"duplicate top-level key",
       kValid + "mesh: cylinder\n",
       3,
       {"key 'mesh'", "duplicate key (first given at line 1)"}},
      {"duplicate nested key",
       kValid + "numerics:\n  flux: roe\n  order: 1\n  flux: hllc\n",
       6,
       {"key 'numerics.flux'", "duplicate key (first given at line 4)"}},
      {"duplicate patch",
       kMesh + "boundaries:\n  wall: {type: slip_wall}\n  wall: {type: symmetry}\n",
       4,
       {"key 'boundaries.wall'", "duplicate key (first given at line 3)"}},
      {"syntax error: unclosed list",
       kValid + "loads: {patches: [wall}\n",
       3,
       {"YAML syntax error"}},
      {"syntax error: bad indentation",
       kValid + "time:\n  cfl: 1\n    mode: steady\n",
       5,
       {"YAML syntax error"}},
      {"syntax error: unknown alias", kValid + "time: {cfl: *nothing}\n", 3, {"YAML syntax error"}},
      {"empty document", "", 1, {"empty document"}},
      {"only comments", "# a case\n\n# nothing yet\n", 1, {"empty document"}},
      {"list document",
       "- mesh: box\n",
       1,
       {"expected a map of settings at the top level, got a list"}},
      {"scalar document", "just text\n", 1, {"expected a map of settings at the top level"}},
      {"two documents", kValid + "---\n" + kValid, 4, {"one YAML document"}},
      {"missing mesh", "name: x\n" + kWall, 1, {"key 'mesh'", "missing required key"}},
      {"empty mesh", "mesh: ''\n" + kWall, 1, {"key 'mesh'", "must not be empty"}},
      {"mesh neither file nor spec",
       "mesh: nowhere.cgns\n" + kWall,
       1,
       {"key 'mesh'", "no such mesh file", "not a generator spec"}},
      {"malformed generator spec",
       "mesh: naca(digits=0012\n" + kWall,
       1,
       {"key 'mesh'", "malformed generator spec"}},
      {"missing boundaries", kMesh, 1, {"key 'boundaries'", "missing required key"}},
      {"no patches",
       kMesh + "boundaries: {}\n",
       2,
       {"key 'boundaries'", "at least one patch is required"}},
      {"boundary without type",
       kMesh + "boundaries:\n  wall: {}\n",
       3,
       {"key 'boundaries.wall.type'", "missing required key"}},
      {"pressure_outlet without pressure",
       kMesh + "boundaries:\n  out: {type: pressure_outlet}\n",
       3,
       {"key 'boundaries.out.pressure'", "missing required key", "pressure_outlet"}},
      {"pressure_outlet with zero pressure",
       kMesh + "boundaries:\n  out: {type: pressure_outlet, pressure: 0}\n",
       3,
       {"key 'boundaries.out.pressure'", "must be > 0"}},
      {"pressure on a farfield",
       kMesh + "boundaries:\n  far: {type: farfield, pressure: 1}\n",
       3,
       {"key 'boundaries.far.pressure'", "applies only to type pressure_outlet", "farfield"}},
      {"vortex key with a Riemann initial",
       kValid + "initial:\n  type: riemann\n  radius: 2\n",
       5,
       {"key 'initial.radius'", "applies only to initial type isentropic_vortex",
        "the type is riemann"}},
      {"Riemann key with the default initial",
       kValid + "initial: {axis: x}\n",
       3,
       {"key 'initial.axis'", "applies only to initial type riemann", "freestream (the default)"}},
      {"loads on an unknown patch",
       kValid + "loads: {patches: [wall, wing]}\n",
       3,
       {"key 'loads.patches[1]'", "no boundary patch 'wing'", "patches in 'boundaries': wall"}},
      {"loads patch twice",
       kValid + "loads: {patches: [wall, wall]}\n",
       3,
       {"key 'loads.patches[1]'", "listed twice"}},
      {"empty name", kValid + "name: \"\"\n", 3, {"key 'name'", "must not be empty"}},
      {"list as a name",
       kValid + "name: [a]\n",
       3,
       {"key 'name'", "expected a string, got a list"}},
      {"map as a key", kValid + "? {a: 1}\n: 2\n", 3, {"expected a plain key, got a map"}},
  };
}

}  // namespace

TEST_CASE("Bad case files: one message with the file, line, key and the reason") {
  const std::vector<BadCase> cases = bad_cases();
  REQUIRE(cases.size() >= 25);
  for (const BadCase& bad : cases) {
    INFO(bad.what << "\n--- text ---\n" << bad.text);
    const std::string message = error_of(bad.text);
    INFO("message: " << message);
    REQUIRE_FALSE(message.empty());
    CHECK_THAT(message, Catch::StartsWith("cases/bad.yaml:" + std::to_string(bad.line) + ":"));
    for (const std::string& word : bad.words) {
      CHECK_THAT(message, Catch::Contains(word));
    }
  }
}

TEST_CASE("No input crashes the parser: every failure is a CaseError") {
  SECTION("deep nesting") {
    const std::string deep = "mesh: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
    CHECK_THROWS_AS(parse_case_text(deep, "deep.yaml"), CaseError);
    const std::string deep_maps = "mesh: box\n" + std::string(5000, '{');
    CHECK_THROWS_AS(parse_case_text(deep_maps, "deep.yaml"), CaseError);
  }
  SECTION("every single-character corruption of a full case") {
    const std::string text = kFullCase;
    const char replacements[] = {'\0', ':', '[', '{', '-', '"', '\t', '\n', '#', '*', '&', 'x'};
    int failures = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      for (const char replacement : replacements) {
        std::string corrupt = text;
        corrupt[i] = replacement;
        try {
          const FlowCase c = parse_case_text(corrupt, "corrupt.yaml");
          check_round_trip(c);
        } catch (const CaseError&) {
          ++failures;
        }
      }
      std::string shorter = text;
      shorter.erase(i, 1);
      try {
        parse_case_text(shorter, "corrupt.yaml");
      } catch (const CaseError&) {
        ++failures;
      }
    }
    CHECK(failures > 0);
  }
}

TEST_CASE("Moving bodies: body and motion sections parse, resolve and round-trip") {
  for (const char* name : {"naca0012_release", "naca0012_pitch", "freestream_moving"}) {
    INFO(name);
    const FlowCase c = parse_case_file(std::string(REDYN_SOURCE_DIR) + "/cases/" + name + ".yaml");
    CHECK(c.motion.enabled);
    check_round_trip(c);
  }
  const FlowCase release =
      parse_case_file(std::string(REDYN_SOURCE_DIR) + "/cases/naca0012_release.yaml");
  using Mode = redyn::dynamics::DofSettings::Mode;
  CHECK(release.motion.hold);
  CHECK(release.motion.body.dofs[redyn::dynamics::RotationZ].mode == Mode::Free);
  CHECK(release.motion.body.dofs[redyn::dynamics::TranslationY].mode == Mode::Locked);
  CHECK(release.motion.body.initial.euler_deg[2] == -10.0);
  CHECK(release.motion.body.mass.inertia[2][2] == 4.0);
  const FlowCase pitch =
      parse_case_file(std::string(REDYN_SOURCE_DIR) + "/cases/naca0012_pitch.yaml");
  CHECK(pitch.motion.forced_given);
  CHECK(pitch.motion.forced.k_given);
  CHECK(pitch.motion.forced.k == 0.1);
  CHECK(pitch.time.unsteady_scheme == redyn::dynamics::TimeSettings::UnsteadyScheme::DualTime);
  const std::string base = "mesh: box\nboundaries: {wall: {type: slip_wall}}\n";
  CHECK_THAT(error_of(base + "motion: {kind: pitch, amplitude_deg: 2}\n"),
             Catch::Contains("missing required key: the frequency"));
  CHECK_THAT(error_of(base + "motion: {kind: pitch, k: 0.1, omega: 1}\n"),
             Catch::Contains("omega or k, not both"));
  CHECK_THAT(error_of(base + "body: {dofs: {pitch: free}}\nmotion: {kind: pitch, k: 0.1}\n"),
             Catch::Contains("body.dofs sets free"));
  CHECK_THAT(error_of(base + "body: {dofs: {pitch: spinning}}\n"),
             Catch::Contains("allowed values: free, locked"));
  CHECK_THAT(error_of(base + "body: {inertia: [[1, 2, 0], [0, 1, 0], [0, 0, 1]]}\n"),
             Catch::Contains("not a valid inertia tensor"));
  CHECK_THAT(error_of(base + "time: {mode: unsteady, unsteady_scheme: dual_time, end_time: 1}\n"),
             Catch::Contains("needs a physical time step"));
}

namespace {

const char* const kChimeraCase = R"yaml(name: two_grids
grids:
  - name: body
    mesh: "naca(level=coarse,farfield_radius=1.5)"
    motion: body
    boundaries: {wall: {type: slip_wall}}
  - {name: background, mesh: "translate(of=cylinder(radius=1.5),dx=0.5)", boundaries: {farfield: {type: farfield}}}
chimera:
  interfaces:
    - {name: circle, a: {grid: body, patch: farfield}, b: {grid: background, patch: wall}, coupling: conservative, gap_tolerance: 0.25}
  overset:
    grids: [{grid: background}, {grid: body, wall: [wall], outer: [farfield]}]
    hole_offset: 0.01
    fringe_donors: false
freestream: {mach: 0.5}
loads: {patches: [wall]}
motion: {kind: pitch, k: 0.1, amplitude_deg: 1}
)yaml";

std::string chimera_error(const std::string& text) {
  try {
    parse_case_text(text, "cases/bad.yaml");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Chimera cases: grids and chimera sections parse, resolve and round-trip") {
  const FlowCase c = parse_case_text(kChimeraCase, "cases/two_grids.yaml");
  REQUIRE(c.grids.size() == 2);
  CHECK(c.grids[0].name == "body");
  CHECK(c.grids[0].moves_with_body);
  CHECK_FALSE(c.grids[1].moves_with_body);
  CHECK(c.grids[1].boundaries.at("farfield").kind == BoundarySettings::Kind::Farfield);
  REQUIRE(c.chimera.interfaces.size() == 1);
  const auto& i = c.chimera.interfaces[0];
  CHECK(i.grid_a == "body");
  CHECK(i.patch_b == "wall");
  CHECK(i.coupling == redyn::dynamics::InterfaceSettings::Coupling::Conservative);
  CHECK(i.gap_tolerance == 0.25);
  CHECK(c.chimera.overset.enabled);
  CHECK(c.chimera.overset.grids[1].wall == std::vector<std::string>{"wall"});
  CHECK(c.chimera.overset.hole_offset == 0.01);
  CHECK_FALSE(c.chimera.overset.fringe_donors);
  CHECK(c.mesh.empty());
  CHECK(c.boundaries.empty());
  const FlowCase again = parse_case_text(resolved_case_yaml(c), "cases/two_grids.yaml");
  CHECK(again == c);
  CHECK(i.partner_states == redyn::dynamics::InterfaceSettings::PartnerStates::Nodal);
  CHECK_THAT(resolved_case_yaml(c), Catch::Contains("partner_states: nodal"));
  // eq. (1) with partner states carried by their gradients: parsed, echoed, round-tripped.
  std::string text = kChimeraCase;
  const std::string from = "coupling: conservative";
  text.replace(text.find(from), from.size(), "coupling: extrapolation, partner_states: gradient");
  const FlowCase g = parse_case_text(text, "cases/two_grids.yaml");
  REQUIRE(g.chimera.interfaces.size() == 1);
  CHECK(g.chimera.interfaces[0].coupling ==
        redyn::dynamics::InterfaceSettings::Coupling::Extrapolation);
  CHECK(g.chimera.interfaces[0].partner_states ==
        redyn::dynamics::InterfaceSettings::PartnerStates::Gradient);
  const std::string echo = resolved_case_yaml(g);
  CHECK_THAT(echo, Catch::Contains("partner_states: gradient"));
  const FlowCase g_again = parse_case_text(echo, "cases/two_grids.yaml");
  CHECK(g_again == g);
  CHECK_FALSE(g_again == c);
  const std::string to = "partner_states: gradient";
  text.replace(text.find(to), to.size(), "partner_states: mean_gradient");
  const FlowCase m = parse_case_text(text, "cases/two_grids.yaml");
  CHECK(m.chimera.interfaces[0].partner_states ==
        redyn::dynamics::InterfaceSettings::PartnerStates::MeanGradient);
  CHECK_THAT(resolved_case_yaml(m), Catch::Contains("partner_states: mean_gradient"));
  CHECK(parse_case_text(resolved_case_yaml(m), "cases/two_grids.yaml") == m);
}

TEST_CASE("Chimera cases: mistakes are named with their key and line") {
  const std::string base = kChimeraCase;
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = base;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };
  CHECK_THAT(
      chimera_error(replaced("grid: background, patch: wall", "grid: backgrund, patch: wall")),
      Catch::Contains("no grid 'backgrund'") && Catch::Contains("cases/bad.yaml:10:"));
  CHECK_THAT(chimera_error(replaced("coupling: conservative", "coupling: average")),
             Catch::Contains("chimera.interfaces[0].coupling") &&
                 Catch::Contains("extrapolation, conservative"));
  CHECK_THAT(chimera_error(replaced("coupling: conservative",
                                    "coupling: extrapolation, partner_states: linear")),
             Catch::Contains("chimera.interfaces[0].partner_states") &&
                 Catch::Contains("nodal, gradient, mean_gradient") &&
                 Catch::Contains("cases/bad.yaml:10:"));
  CHECK_THAT(chimera_error(replaced("coupling: conservative",
                                    "coupling: conservative, partner_states: gradient")),
             Catch::Contains("chimera.interfaces[0].partner_states") &&
                 Catch::Contains("only for 'coupling: extrapolation'") &&
                 Catch::Contains("cases/bad.yaml:10:"));
  CHECK_THAT(chimera_error(replaced("motion: body", "motion: rotating")),
             Catch::Contains("grids[0].motion") && Catch::Contains("fixed, body"));
  CHECK_THAT(chimera_error(replaced("name: background", "name: body")),
             Catch::Contains("a second grid named 'body'"));
  CHECK_THAT(
      chimera_error(replaced("grid: body, patch: farfield", "grid: background, patch: farfield")),
      Catch::Contains("both sides are on grid 'background'"));
  CHECK_THAT(chimera_error(replaced("hole_offset: 0.01", "hole_ofset: 0.01")),
             Catch::Contains("chimera.overset.hole_ofset"));
  CHECK_THAT(chimera_error("mesh: \"naca\"\n" + base),
             Catch::Contains("key 'mesh'") && Catch::Contains("'grids'"));
  CHECK_THAT(chimera_error(replaced("chimera:\n", "chimeras:\n")), Catch::Contains("chimeras"));
  CHECK_THAT(chimera_error(replaced("loads: {patches: [wall]}", "loads: {patches: [wal]}")),
             Catch::Contains("no boundary patch 'wal'"));
  CHECK_THAT(chimera_error("name: x\nmesh: \"naca\"\nboundaries: {wall: {type: slip_wall}}\n"
                           "chimera: {interfaces: []}\n"),
             Catch::Contains("applies only to a case with 'grids'"));
  CHECK_THAT(chimera_error(base + "time: {krylov_iterations: 10}\n"),
             Catch::Contains("time.krylov_iterations") &&
                 Catch::Contains("applies only to a single-grid case"));
  CHECK_THAT(chimera_error(base + "time: {cfl_adapt: true}\n"),
             Catch::Contains("time.cfl_adapt") && Catch::Contains("cases/bad.yaml:18:"));
}

TEST_CASE("motion.periodicity parses, round-trips and rejects what cannot be checked") {
  // M 0.5 (V = 0.5), L = 1, k = 0.1: omega = 0.1, a period of 20 pi = 62.83.
  const std::string base =
      "mesh: box\nboundaries: {wall: {type: slip_wall}}\nfreestream: {mach: 0.5}\n"
      "time: {mode: unsteady, unsteady_scheme: dual_time, time_step: 1, end_time: 400}\n";
  const FlowCase c = parse_case_text(
      base +
          "motion: {kind: pitch, k: 0.1, amplitude_deg: 1, periodicity: {tolerance: 0.002, "
          "startup_periods: 2, analysis_periods: 4}}\n",
      "cases/p.yaml");
  CHECK(c.motion.forced.periodicity.enabled);
  CHECK(c.motion.forced.periodicity.tolerance == 0.002);
  CHECK(c.motion.forced.periodicity.startup_periods == 2);
  CHECK(c.motion.forced.periodicity.analysis_periods == 4);
  check_round_trip(c);
  const FlowCase defaults = parse_case_text(
      base + "motion: {kind: pitch, k: 0.1, amplitude_deg: 1, periodicity: {}}\n", "cases/p.yaml");
  CHECK(defaults.motion.forced.periodicity.enabled);
  CHECK(defaults.motion.forced.periodicity.tolerance == 1e-2);
  CHECK(defaults.motion.forced.periodicity.startup_periods == 1);
  CHECK(defaults.motion.forced.periodicity.analysis_periods == 3);
  CHECK_FALSE(parse_case_text(base + "motion: {kind: pitch, k: 0.1, amplitude_deg: 1}\n", "p.yaml")
                  .motion.forced.periodicity.enabled);

  CHECK_THAT(error_of(base + "motion: {kind: pitch, k: 0.1, periodicity: {tolerence: 1}}\n"),
             Catch::Contains("motion.periodicity.tolerence") && Catch::Contains("tolerance"));
  CHECK_THAT(error_of(base + "motion: {kind: pitch, k: 0.1, periodicity: {analysis_periods: 1}}\n"),
             Catch::Contains("motion.periodicity.analysis_periods"));
  CHECK_THAT(error_of(base + "motion: {kind: pitch, k: 0.1, periodicity: {tolerance: -1}}\n"),
             Catch::Contains("motion.periodicity.tolerance"));
  CHECK_THAT(error_of(base + "motion: {kind: pitch_plunge, k: 0.1, periodicity: {}}\n"),
             Catch::Contains("motion.periodicity") && Catch::Contains("pitch, plunge or yaw"));
  // 1 + 3 periods need t >= 251; 6 + 2 need 503 > 400.
  CHECK_THAT(
      error_of(base + "motion: {kind: pitch, k: 0.1, periodicity: {startup_periods: 6, "
                      "analysis_periods: 2}}\n"),
      Catch::Contains("motion.periodicity") && Catch::Contains("time.end_time 400 is shorter"));
  CHECK_THAT(error_of("mesh: box\nboundaries: {wall: {type: slip_wall}}\nfreestream: {mach: 0.5}\n"
                      "motion: {kind: pitch, k: 0.1, periodicity: {}}\n"),
             Catch::Contains("needs time.mode unsteady"));
}

TEST_CASE("motion.kind yaw parses, round-trips, and rejects what the yaw analysis excludes") {
  const std::string base =
      "mesh: box\nboundaries: {wall: {type: slip_wall}}\n"
      "time: {mode: unsteady, unsteady_scheme: dual_time, time_step: 1, end_time: 400}\n";
  const FlowCase c =
      parse_case_text(base +
                          "freestream: {mach: 0.5}\nmotion: {kind: yaw, k: 0.1, amplitude_deg: 2, "
                          "mean_alpha_deg: 20, phase_deg: 10, periodicity: {}}\n",
                      "cases/y.yaml");
  CHECK(c.motion.forced.kind == redyn::dynamics::ForcedMotionSettings::Kind::Yaw);
  CHECK(c.motion.forced.amplitude_deg == 2.0);
  CHECK(c.motion.forced.mean_alpha_deg == 20.0);
  CHECK(c.motion.forced.periodicity.enabled);
  check_round_trip(c);
  CHECK_THAT(error_of(base + "freestream: {mach: 0.5, beta_deg: 3}\n"
                             "motion: {kind: yaw, k: 0.1, amplitude_deg: 2}\n"),
             Catch::Contains("motion.kind") && Catch::Contains("freestream.beta_deg must be 0"));
  CHECK_THAT(error_of(base + "freestream: {mach: 0.5}\nmotion: {kind: yaw, k: 0.1}\n"),
             Catch::Contains("motion.amplitude_deg") && Catch::Contains("yaw amplitude"));
  CHECK_THAT(error_of(base + "freestream: {mach: 0.5}\nbody: {dofs: {yaw: free}}\n"
                             "motion: {kind: yaw, k: 0.1, amplitude_deg: 2}\n"),
             Catch::Contains("motion.kind") && Catch::Contains("sets free"));
  CHECK_THAT(error_of(base + "freestream: {mach: 0.5}\nmotion: {kind: yow, k: 0.1}\n"),
             Catch::Contains("motion.kind") && Catch::Contains("yaw"));
}

TEST_CASE("every case file in cases/ parses and round-trips (sweep files excepted)") {
  int parsed = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(REDYN_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("\nbase:") != std::string::npos) continue;  // a sweep (apps/sweep_config.hpp)
    INFO(entry.path().string());
    const FlowCase c = parse_case_file(entry.path().string());
    check_round_trip(c);
    ++parsed;
  }
  CHECK(parsed >= 30);
}
