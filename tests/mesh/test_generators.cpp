// 2-D mesh generators: rectangle, ramp channel, and the hybrid O-grids (NACA 4-digit airfoil,
// cylinder, Soyuz-like capsule). Counts from the parameters, positive orientation, exact or
// bounded total area, conformity and patch coverage, cell quality, determinism.
#include "mesh/generators/bodies.hpp"
#include "mesh/generators/element_measure.hpp"
#include "mesh/generators/polar.hpp"
#include "mesh/generators/structured.hpp"
#include "mesh/mesh_error.hpp"
#include "test_generators_checks.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace redyn::mesh;
using namespace redyn::mesh::test_generators;

namespace {

constexpr double pi = std::numbers::pi;

/// Cells (i, j) of an nx x ny lattice with i + j even (the quadrilaterals of type=mixed).
Index even_cells(int nx, int ny) {
  return static_cast<Index>(((nx + 1) / 2) * ((ny + 1) / 2) + (nx / 2) * (ny / 2));
}

/// Shoelace area of a closed polyline.
double polygon_area(const std::vector<Vec3>& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

/// Checks shared by every O-grid: counts, orientation, conformity, quality, far field on the
/// circle, first layer height.
void check_ogrid(const Zone& z, const OGridResolution& r, bool half, const Vec3& centre) {
  const Index m = half ? r.surface_cells / 2 + 1 : r.surface_cells;
  const Index cells = half ? r.surface_cells / 2 : r.surface_cells;
  const int n = r.ogrid.normal_cells;
  const int q = r.ogrid.quad_layers;
  CHECK(z.dimension == 2);
  CHECK(z.node_count() == m * (n + 1));
  CHECK(count_of(z, ElementType::Quadrilateral) == cells * q);
  CHECK(count_of(z, ElementType::Triangle) == 2 * cells * (n - q));
  CHECK(min_signed_measure(z) > 0.0);
  CHECK(conformity_problem(z).empty());
  // "Not badly skewed": every quadrilateral convex (the O-grid builder checks corners, here the
  // angles are measured independently); the largest angle is the one of the two cells at a
  // closed trailing edge, 180 - (trailing-edge angle)/2 = 171.7 deg for NACA 0012.
  const auto [lo, hi] = angle_range_2d(z);
  CHECK(lo > 1.5);
  CHECK(hi < 175.0);
  for (Index i = 0; i < m; ++i) {
    CHECK(norm(z.coordinates[n * m + i] - centre) == Approx(r.ogrid.farfield_radius));
  }
  // First layer: node (i,1) at first_cell_height from the wall node (i,0) (the far-field
  // correction of the layer distance is O((h / R)^2) there).
  for (Index i = 0; i < m; ++i) {
    CHECK(norm(z.coordinates[m + i] - z.coordinates[i]) ==
          Approx(r.ogrid.first_cell_height).epsilon(1e-6));
  }
  CHECK(z.find_patch("wall") != nullptr);
  CHECK(z.find_patch("wall")->faces.size() == cells);
  CHECK(z.find_patch("farfield")->faces.size() == cells);
  if (half) {
    REQUIRE(z.find_patch("axis") != nullptr);
    CHECK(z.find_patch("axis")->faces.size() == 2 * n);
    for (const Index v : z.find_patch("axis")->faces.nodes) {
      CHECK(z.coordinates[v].y == 0.0);
    }
  } else {
    CHECK(z.find_patch("axis") == nullptr);
  }
}

const std::vector<ResolutionLevel> all_levels{ResolutionLevel::Coarse, ResolutionLevel::Medium,
                                              ResolutionLevel::Fine};

}  // namespace

TEST_CASE("signed_measure of reference elements", "[generators]") {
  const std::vector<Vec3> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  CHECK(signed_measure(ElementType::Quadrilateral, square) == Approx(1.0));
  const std::vector<Vec3> cw{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}};
  CHECK(signed_measure(ElementType::Triangle, cw) == Approx(-0.5));
  const std::vector<Vec3> cube{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  CHECK(signed_measure(ElementType::Hexahedron, cube) == Approx(1.0));
  const std::vector<Vec3> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK(signed_measure(ElementType::Tetrahedron, tet) == Approx(1.0 / 6.0));
  const std::vector<Vec3> pyramid{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 3}};
  CHECK(signed_measure(ElementType::Pyramid, pyramid) == Approx(1.0));
  const std::vector<Vec3> prism{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}};
  CHECK(signed_measure(ElementType::Prism, prism) == Approx(1.0));
  const std::vector<Vec3> flipped{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
  CHECK(signed_measure(ElementType::Tetrahedron, flipped) == Approx(-1.0 / 6.0));
}

TEST_CASE("rectangle: counts, orientation, exact area, conformity for every type", "[generators]") {
  for (const CellType2d type : {CellType2d::Quad, CellType2d::Tri, CellType2d::Mixed}) {
    for (const auto& [nx, ny] : {std::pair{1, 1}, std::pair{5, 3}, std::pair{4, 7}}) {
      RectangleParameters p;
      p.x0 = -1.0;
      p.x1 = 2.0;
      p.y0 = 0.5;
      p.y1 = 1.25;
      p.nx = nx;
      p.ny = ny;
      p.type = type;
      const Zone z = generate_rectangle(p);
      INFO("type " << to_string(type) << " " << nx << "x" << ny);
      CHECK(z.node_count() == (nx + 1) * (ny + 1));
      const Index quads = type == CellType2d::Quad    ? nx * ny
                          : type == CellType2d::Mixed ? even_cells(nx, ny)
                                                      : 0;
      CHECK(count_of(z, ElementType::Quadrilateral) == quads);
      CHECK(count_of(z, ElementType::Triangle) == 2 * (nx * ny - quads));
      CHECK(min_signed_measure(z) > 0.0);
      CHECK(total_measure(z) == Approx(3.0 * 0.75).epsilon(1e-13));
      CHECK(conformity_problem(z).empty());
      CHECK(z.patches.size() == 4);
      CHECK(patch_measure(z, "xmin") == Approx(0.75));
      CHECK(patch_measure(z, "xmax") == Approx(0.75));
      CHECK(patch_measure(z, "ymin") == Approx(3.0));
      CHECK(patch_measure(z, "ymax") == Approx(3.0));
      CHECK(z.find_patch("xmin")->faces.size() == ny);
      CHECK(z.find_patch("ymax")->faces.size() == nx);
    }
  }
  RectangleParameters bad;
  bad.nx = 0;
  CHECK_THROWS_AS(generate_rectangle(bad), MeshError);
  bad.nx = 2;
  bad.x1 = bad.x0;
  CHECK_THROWS_AS(generate_rectangle(bad), MeshError);
}

TEST_CASE("ramp: counts, exact area, wall on the ramp, conformity", "[generators]") {
  for (const double angle : {40.0, 15.0}) {
    for (const CellType2d type : {CellType2d::Quad, CellType2d::Tri, CellType2d::Mixed}) {
      RampParameters p;
      p.angle_deg = angle;
      p.type = type;
      p.growth_ratio = type == CellType2d::Quad ? 1.05 : 1.0;
      const Zone z = generate_ramp(p);
      INFO("angle " << angle << " type " << to_string(type));
      CHECK(z.node_count() == (p.nx + 1) * (p.ny + 1));
      const Index quad_rows = type == CellType2d::Quad    ? p.ny
                              : type == CellType2d::Mixed ? (p.ny + 1) / 2
                                                          : 0;
      CHECK(count_of(z, ElementType::Quadrilateral) == p.nx * quad_rows);
      CHECK(count_of(z, ElementType::Triangle) == 2 * p.nx * (p.ny - quad_rows));
      CHECK(min_signed_measure(z) > 0.0);
      CHECK(conformity_problem(z).empty());
      // ramp_start = 0.5 is a lattice column (nx * x_r / L = 48), so the area is exact:
      // L H - (L - x_r)^2 tan(angle) / 2.
      const double slope = std::tan(angle * pi / 180.0);
      const double run = p.length - p.ramp_start;
      CHECK(total_measure(z) ==
            Approx(p.length * p.height - 0.5 * run * run * slope).epsilon(1e-13));
      CHECK(patch_measure(z, "inflow") == Approx(p.height));
      CHECK(patch_measure(z, "outflow") == Approx(p.height - run * slope));
      CHECK(patch_measure(z, "symmetry") == Approx(p.length));
      CHECK(patch_measure(z, "wall") == Approx(p.ramp_start + run / std::cos(angle * pi / 180)));
      for (const Index v : z.find_patch("wall")->faces.nodes) {
        const Vec3& x = z.coordinates[v];
        CHECK(x.y == Approx(std::max(0.0, (x.x - p.ramp_start) * slope)).margin(1e-14));
      }
    }
  }
  RampParameters steep;
  steep.angle_deg = 60.0;  // the ramp would pierce the top
  CHECK_THROWS_AS(generate_ramp(steep), MeshError);
}

TEST_CASE("naca4_section: closed trailing edge, clustering, thickness and camber", "[generators]") {
  const std::vector<Vec3> s = naca4_section("0012", 144);
  REQUIRE(s.size() == 144);
  CHECK(s[0] == Vec3{1.0, 0.0, 0.0});
  CHECK(s[72] == Vec3{0.0, 0.0, 0.0});
  CHECK(polygon_area(s) > 0.0);
  // Symmetric: lower point i mirrors upper point 144 - i.
  for (int i = 1; i < 72; ++i) {
    CHECK(s[144 - i].x == Approx(s[i].x));
    CHECK(s[144 - i].y == Approx(-s[i].y));
  }
  // Area of the closed-TE section: 2 * 5t * (2/3 0.2969 - 0.1260/2 - 0.3516/3 + 0.2843/4 -
  // 0.1036/5) = 0.680876 t; the inscribed polygon loses O(h^2) (the sqrt leading edge is
  // resolved by the cosine clustering), below 0.1% at 72 points a side.
  const double exact =
      0.12 * 10.0 * (2.0 / 3.0 * 0.2969 - 0.1260 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5);
  CHECK(polygon_area(s) == Approx(exact).epsilon(1e-3));
  CHECK(polygon_area(s) < exact);
  // Cosine clustering: spacing at the edges much finer than at mid-chord.
  CHECK(norm(s[1] - s[0]) < 0.05 * norm(s[37] - s[36]));
  CHECK(norm(s[72] - s[71]) < 0.25 * norm(s[37] - s[36]));
  // 2412: maximum camber 0.02 at x = 0.4, thickness 12%.
  const std::vector<Vec3> c = naca4_section("2412", 288);
  double top = 0.0;
  double bottom = 0.0;
  for (const Vec3& p : c) {
    top = std::max(top, p.y);
    bottom = std::min(bottom, p.y);
  }
  CHECK(top - bottom == Approx(0.12).epsilon(0.02));
  CHECK(top + bottom > 0.02);  // cambered: upper surface higher than the lower is deep
  CHECK_THROWS_AS(naca4_section("12345", 144), MeshError);
  CHECK_THROWS_AS(naca4_section("0000", 144), MeshError);
  CHECK_THROWS_AS(naca4_section("2012", 144), MeshError);
  CHECK_THROWS_AS(naca4_section("0012", 143), MeshError);
}

TEST_CASE("naca O-grid at every level: counts, orientation, area, conformity, quality",
          "[generators]") {
  const std::array<Index, 3> expected_nodes{5328, 21024, 83520};
  for (const char* digits : {"0012", "2412"}) {
    for (std::size_t l = 0; l < all_levels.size(); ++l) {
      const OGridResolution r = naca_resolution(all_levels[l]);
      const Zone z = generate_naca(digits, r);
      INFO(digits << " level " << to_string(all_levels[l]));
      CHECK(z.name == std::string("naca") + digits);
      CHECK(z.node_count() == expected_nodes[l]);
      check_ogrid(z, r, false, {0.5, 0.0, 0.0});
      // Area = far-field polygon (inscribed, uniform angles) - airfoil polygon.
      const int s = r.surface_cells;
      const double far = 0.5 * s * std::pow(r.ogrid.farfield_radius, 2) * std::sin(2 * pi / s);
      CHECK(total_measure(z) ==
            Approx(far - polygon_area(naca4_section(digits, s))).epsilon(1e-11));
    }
  }
  CHECK(naca_resolution(ResolutionLevel::Medium).surface_cells *
            (naca_resolution(ResolutionLevel::Medium).ogrid.normal_cells + 1) >=
        20000);
}

TEST_CASE("cylinder O-grid: annulus area within the polygonal error, full and half",
          "[generators]") {
  for (const ResolutionLevel level : all_levels) {
    for (const bool half : {false, true}) {
      const double radius = 0.75;
      const OGridResolution r = cylinder_resolution(level, radius, 15.0);
      const Zone z = generate_cylinder(radius, half, r);
      INFO("level " << to_string(level) << " half " << half);
      check_ogrid(z, r, half, {0.0, 0.0, 0.0});
      // Both circles are inscribed regular s-gons: area (s/2) sin(2 pi/s) (R^2 - r^2), which
      // falls short of pi (R^2 - r^2) by the relative error 1 - sin(x)/x <= x^2/6, x = 2 pi/s.
      const int s = r.surface_cells;
      const double annulus = (half ? 0.5 : 1.0) * pi * (15.0 * 15.0 - radius * radius);
      const double polygon = annulus * std::sin(2 * pi / s) / (2 * pi / s);
      CHECK(total_measure(z) == Approx(polygon).epsilon(1e-12));
      const double x = 2 * pi / s;
      CHECK(annulus - total_measure(z) > 0.0);
      CHECK((annulus - total_measure(z)) / annulus <= x * x / 6.0);
      // Wall nodes on the circle, first layer along the radius.
      for (Index v : z.find_patch("wall")->faces.nodes) {
        CHECK(norm(z.coordinates[v]) == Approx(radius));
      }
    }
  }
}

TEST_CASE("disc and annulus: counts, orientation, exact polygon areas, common circles",
          "[generators]") {
  const double pi = std::numbers::pi;
  const int n = 48;
  DiscParameters d;
  d.radius = 1.5;
  d.surface_cells = n;
  d.rings = 5;
  const Zone disc = generate_disc(d);
  CHECK(disc.node_count() == (n / 4 + 1) * (n / 4 + 1) + d.rings * n);
  CHECK(disc.elements.size() == (n / 4) * (n / 4) + d.rings * n);
  CHECK(conformity_problem(disc).empty());
  CHECK(min_signed_measure(disc) > 0.0);
  // An inscribed regular n-gon: (n/2) R^2 sin(2 pi/n).
  const auto polygon = [&](double r) { return 0.5 * n * r * r * std::sin(2 * pi / n); };
  CHECK(total_measure(disc) == Approx(polygon(1.5)).epsilon(1e-13));
  CHECK(patch_measure(disc, "farfield") == Approx(2 * n * 1.5 * std::sin(pi / n)).epsilon(1e-13));
  for (Index v : disc.find_patch("farfield")->faces.nodes) {
    CHECK(norm(disc.coordinates[v]) == Approx(1.5).epsilon(1e-15));
  }

  AnnulusParameters a;
  a.inner_radius = 1.5;
  a.outer_radius = 4.0;
  a.surface_cells = n;
  a.rings = 7;
  const Zone annulus = generate_annulus(a);
  CHECK(annulus.node_count() == (a.rings + 1) * n);
  CHECK(conformity_problem(annulus).empty());
  CHECK(min_signed_measure(annulus) > 0.0);
  CHECK(total_measure(annulus) == Approx(polygon(4.0) - polygon(1.5)).epsilon(1e-13));
  CHECK(patch_measure(annulus, "inner") == Approx(patch_measure(disc, "farfield")).epsilon(1e-15));

  // The disc's circle is the annulus' inner circle, and the disc continued by the annulus'
  // rings is the union of both, node for node and bit for bit.
  const Index core = (n / 4 + 1) * (n / 4 + 1);
  const Index circle = core + (d.rings - 1) * n;
  for (Index i = 0; i < n; ++i) {
    CHECK(disc.coordinates[circle + i].x == annulus.coordinates[i].x);
    CHECK(disc.coordinates[circle + i].y == annulus.coordinates[i].y);
  }
  DiscParameters whole = d;
  whole.outer_radius = 4.0;
  whole.outer_rings = a.rings;
  const Zone joined = generate_disc(whole);
  CHECK(joined.node_count() == disc.node_count() + annulus.node_count() - n);
  for (Index v = 0; v < annulus.node_count(); ++v) {
    CHECK(joined.coordinates[circle + v].x == annulus.coordinates[v].x);
    CHECK(joined.coordinates[circle + v].y == annulus.coordinates[v].y);
  }
  CHECK(total_measure(joined) == Approx(polygon(4.0)).epsilon(1e-13));
  CHECK(conformity_problem(joined).empty());

  DiscParameters bad = d;
  bad.surface_cells = 20;
  CHECK_THROWS_WITH(generate_disc(bad), Catch::Contains("multiple of 8"));
  bad = d;
  bad.outer_rings = 2;
  CHECK_THROWS_WITH(generate_disc(bad), Catch::Contains("outer_radius"));
  AnnulusParameters inverted = a;
  inverted.outer_radius = 1.0;
  CHECK_THROWS_WITH(generate_annulus(inverted), Catch::Contains("outer_radius"));
}

TEST_CASE("cylinder forebody: the half O-grid turned to x <= 0, outflow plane x = 0",
          "[generators]") {
  const double radius = 0.5;
  const OGridResolution r = cylinder_resolution(ResolutionLevel::Coarse, radius, 3.0);
  const Zone half = generate_cylinder(radius, true, r);
  const Zone z = generate_cylinder_forebody(radius, r);
  REQUIRE(z.node_count() == half.node_count());
  CHECK(z.element_count() == half.element_count());
  CHECK(min_signed_measure(z) > 0.0);
  CHECK(conformity_problem(z).empty());
  CHECK(total_measure(z) == Approx(total_measure(half)).epsilon(1e-14));
  for (Index i = 0; i < z.node_count(); ++i) {
    CHECK(z.coordinates[i].x <= 1e-15);
    CHECK(z.coordinates[i].x == -half.coordinates[i].y);
    CHECK(z.coordinates[i].y == half.coordinates[i].x);
  }
  CHECK(z.find_patch("axis") == nullptr);
  REQUIRE(z.find_patch("outflow") != nullptr);
  CHECK(z.find_patch("outflow")->faces.size() == 2 * r.ogrid.normal_cells);
  for (const Index v : z.find_patch("outflow")->faces.nodes) {
    CHECK(z.coordinates[v].x == 0.0);
    CHECK(std::abs(z.coordinates[v].y) >= radius);
  }
  for (Index v : z.find_patch("wall")->faces.nodes) {
    CHECK(norm(z.coordinates[v]) == Approx(radius));
  }
  // The stagnation line y = 0 ahead of the body is a grid line (the case tests read it).
  int on_line = 0;
  for (const Vec3& v : z.coordinates) on_line += std::abs(v.y) < 1e-12 && v.x <= -radius ? 1 : 0;
  CHECK(on_line == r.ogrid.normal_cells + 1);
}

TEST_CASE("capsule section: Soyuz-like geometry, tangent joints, full and half", "[generators]") {
  const CapsuleGeometry g;
  for (const bool half : {false, true}) {
    const std::vector<Vec3> s = capsule_section(g, 160, half);
    CHECK(s.size() == (half ? 81u : 160u));
    CHECK(s.front() == Vec3{g.length, 0.0, 0.0});
    CHECK(s[80] == Vec3{0.0, 0.0, 0.0});
    double max_y = 0.0;
    double min_x = 1.0;
    double max_x = 0.0;
    double max_turn = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      max_y = std::max(max_y, std::abs(s[i].y));
      min_x = std::min(min_x, s[i].x);
      max_x = std::max(max_x, s[i].x);
      if (i > 0 && i + 1 < s.size()) {
        const Vec3 a = s[i] - s[i - 1];
        const Vec3 b = s[i + 1] - s[i];
        max_turn = std::max(max_turn, std::atan2(a.x * b.y - a.y * b.x, dot(a, b)));
      }
    }
    CHECK(max_y <= 0.5 * g.diameter + 1e-12);
    CHECK(max_y == Approx(0.5 * g.diameter).epsilon(1e-3));
    CHECK(min_x == 0.0);
    CHECK(max_x == g.length);
    // Smooth (tangent) profile, no corner: small turning between consecutive segments.
    CHECK(max_turn < 20.0 * pi / 180.0);
  }
  // Scaled: all lengths scale with the diameter.
  const CapsuleGeometry big = CapsuleGeometry::soyuz_like(4.4);
  CHECK(big.nose_radius == Approx(2.0 * g.nose_radius));
  CHECK(big.length == Approx(2.0 * g.length));
  // Nose sphere: the first points from the nose lie on the sphere of radius R_n about (R_n, 0).
  const std::vector<Vec3> h = capsule_section(g, 320, true);
  for (std::size_t i = 150; i <= 160; ++i) {
    CHECK(norm(h[i] - Vec3{g.nose_radius, 0.0, 0.0}) == Approx(g.nose_radius));
  }
  CapsuleGeometry flat = g;
  flat.back_radius = 0.0;
  const std::vector<Vec3> f = capsule_section(flat, 160, true);
  CHECK(f[1].x == Approx(flat.length));  // flat back: the first point after the apex at x = L
  CapsuleGeometry bad = g;
  bad.nose_radius = 1.0;  // smaller than D/2: no spherical segment spans the heat shield
  CHECK_THROWS_AS(capsule_section(bad, 160, false), MeshError);
  bad = g;
  bad.length = 0.4;
  CHECK_THROWS_AS(capsule_section(bad, 160, false), MeshError);
}

TEST_CASE("capsule O-grid at every level, full and half, round and flat back", "[generators]") {
  for (const ResolutionLevel level : all_levels) {
    for (const bool half : {false, true}) {
      for (const double back_radius : {2.0, 0.0}) {
        CapsuleGeometry g;
        g.back_radius = back_radius;
        const OGridResolution r = capsule_resolution(level, g);
        const Zone z = generate_capsule(g, half, r);
        INFO("level " << to_string(level) << " half " << half << " back " << back_radius);
        check_ogrid(z, r, half, {0.5 * g.length, 0.0, 0.0});
        const std::vector<Vec3> body = capsule_section(g, r.surface_cells, false);
        const int s = r.surface_cells;
        // Far-field polygon with non-uniform angles: its area from the far-field nodes.
        const Index m = half ? s / 2 + 1 : s;
        std::vector<Vec3> far;
        far.reserve(m);
        for (Index i = 0; i < m; ++i) {
          far.push_back(z.coordinates[r.ogrid.normal_cells * m + i]);
        }
        // The half far-field polyline closes along the axis; the half body is half the body.
        const double expected = polygon_area(far) - (half ? 0.5 : 1.0) * polygon_area(body);
        CHECK(total_measure(z) == Approx(expected).epsilon(1e-11));
      }
    }
  }
}

TEST_CASE("O-grid input checks", "[generators]") {
  const std::vector<Vec3> cw{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  CHECK_THROWS_AS(generate_ogrid(cw, {}), MeshError);
  const std::vector<Vec3> ccw(cw.rbegin(), cw.rend());
  OGridOptions o;
  o.farfield_radius = 20.0;
  CHECK(conformity_problem(generate_ogrid(ccw, o)).empty());
  o.farfield_radius = 1.0;  // inside the body's reach
  CHECK_THROWS_AS(generate_ogrid(ccw, o), MeshError);
  o.farfield_radius = 20.0;
  o.quad_layers = 40;  // more than normal_cells
  CHECK_THROWS_AS(generate_ogrid(ccw, o), MeshError);
  o.quad_layers = 12;
  o.first_cell_height = 1.0;  // wall layers beyond half the far-field distance
  CHECK_THROWS_AS(generate_ogrid(ccw, o), MeshError);
  const std::vector<Vec3> not_on_axis{{1, 0.1, 0}, {0, 1, 0}, {-1, 0, 0}};
  CHECK_THROWS_AS(generate_half_ogrid(not_on_axis, {}), MeshError);
  // Distances: first spacing h, geometric in the wall layers, reaching the total exactly.
  OGridOptions d;
  const std::vector<double> dist = ogrid_layer_distances(d, 30.0);
  REQUIRE(dist.size() == 33u);
  CHECK(dist[1] == Approx(d.first_cell_height));
  CHECK((dist[5] - dist[4]) / (dist[4] - dist[3]) == Approx(d.growth_ratio));
  CHECK(dist.back() == 30.0);
  for (std::size_t k = 1; k < dist.size(); ++k) {
    CHECK(dist[k] > dist[k - 1]);
  }
}

TEST_CASE("2-D generators are deterministic", "[generators]") {
  CHECK(identical(generate_naca("2412", naca_resolution(ResolutionLevel::Coarse)),
                  generate_naca("2412", naca_resolution(ResolutionLevel::Coarse))));
  const CapsuleGeometry g;
  CHECK(identical(generate_capsule(g, true, capsule_resolution(ResolutionLevel::Coarse, g)),
                  generate_capsule(g, true, capsule_resolution(ResolutionLevel::Coarse, g))));
  RampParameters p;
  p.type = CellType2d::Mixed;
  CHECK(identical(generate_ramp(p), generate_ramp(p)));
  RectangleParameters q;
  q.type = CellType2d::Tri;
  CHECK(identical(generate_rectangle(q), generate_rectangle(q)));
}
