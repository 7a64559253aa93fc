#include "mesh/generators/polar.hpp"

#include "mesh/generators/generator_support.hpp"
#include "mesh/mesh_error.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace redyn::mesh {

namespace {

void require(bool condition, const char* source, const std::string& message) {
  if (!condition) throw MeshError(source, message);
}

/// Point i of the circle of radius r: the one formula both generators use, so that their
/// circles coincide bit for bit.
Vec3 circle_point(double r, int i, int count) {
  const double t = 2.0 * std::numbers::pi * i / count;
  return {r * std::cos(t), r * std::sin(t), 0.0};
}

/// Radius of polar layer k of `layers` between r0 and r1.
double layer_radius(double r0, double r1, int k, int layers) { return r0 + (r1 - r0) * k / layers; }

/// Appends `layers` polar layers of `count` points beyond the ring whose nodes are `previous`
/// (counter-clockwise, `count` of them) and the quadrilaterals between them.
void add_polar_layers(Zone& zone, std::vector<Index> previous, double r0, double r1, int layers,
                      int count) {
  for (int k = 1; k <= layers; ++k) {
    std::vector<Index> ring(static_cast<std::size_t>(count));
    const double r = layer_radius(r0, r1, k, layers);
    for (int i = 0; i < count; ++i) {
      ring[static_cast<std::size_t>(i)] = static_cast<Index>(zone.coordinates.size());
      zone.coordinates.push_back(circle_point(r, i, count));
    }
    for (int i = 0; i < count; ++i) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>((i + 1) % count);
      zone.elements.add(ElementType::Quadrilateral, {previous[a], ring[a], ring[b], previous[b]});
    }
    previous = std::move(ring);
  }
}

/// Patches by the radius of a face centroid: the circle of radius r holds the chords whose
/// centroids lie at r cos(pi / count).
int classify_circle(const Vec3& c, double r, int count) {
  const double chord = r * std::cos(std::numbers::pi / count);
  return std::abs(std::hypot(c.x, c.y) - chord) <= 1e-9 * r ? 0 : -1;
}

}  // namespace

Zone generate_disc(const DiscParameters& p) {
  require(p.surface_cells >= 8 && p.surface_cells % 8 == 0, "disc",
          "surface_cells must be a multiple of 8 (got " + std::to_string(p.surface_cells) + ")");
  require(p.rings >= 1, "disc", "rings must be >= 1");
  require(std::isfinite(p.radius) && p.radius > 0.0, "disc", "radius must be > 0");
  require(p.core > 0.0 && p.core <= 0.9, "disc", "core must be in (0, 0.9]");
  require(p.outer_rings >= 0, "disc", "outer_rings must be >= 0");
  require(p.outer_rings == 0 || (std::isfinite(p.outer_radius) && p.outer_radius > p.radius),
          "disc", "outer_radius must be greater than radius when outer_rings > 0");
  const int n = p.surface_cells;
  const int side = n / 4;  // core cells per side (even)
  const double a = p.core * p.radius / std::sqrt(2.0);
  Zone zone;
  zone.name = "disc";
  zone.dimension = 2;
  const auto lattice = [side](int i, int j) { return static_cast<Index>(j * (side + 1) + i); };
  for (int j = 0; j <= side; ++j) {
    for (int i = 0; i <= side; ++i) {
      zone.coordinates.push_back({-a + 2.0 * a * i / side, -a + 2.0 * a * j / side, 0.0});
    }
  }
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      zone.elements.add(ElementType::Quadrilateral, {lattice(i, j), lattice(i + 1, j),
                                                     lattice(i + 1, j + 1), lattice(i, j + 1)});
    }
  }
  // The core's perimeter counter-clockwise from (a, 0): up the right side, along the top, down
  // the left side, along the bottom, up the right side to below (a, 0).
  std::vector<Index> previous(static_cast<std::size_t>(n));
  const int half = side / 2;
  for (int i = 0; i < n; ++i) {
    int s = (i + half) % n;  // steps from the corner (a, -a)
    Index v;
    if (s < side) {
      v = lattice(side, s);
    } else if ((s -= side) < side) {
      v = lattice(side - s, side);
    } else if ((s -= side) < side) {
      v = lattice(0, side - s);
    } else {
      v = lattice(s - side, 0);
    }
    previous[static_cast<std::size_t>(i)] = v;
  }
  std::vector<Vec3> start(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) start[static_cast<std::size_t>(i)] = zone.coordinates[previous[i]];
  for (int k = 1; k <= p.rings; ++k) {
    std::vector<Index> ring(static_cast<std::size_t>(n));
    const double s = static_cast<double>(k) / p.rings;
    for (int i = 0; i < n; ++i) {
      const Vec3 c = circle_point(p.radius, i, n);
      const Vec3& q = start[static_cast<std::size_t>(i)];
      ring[static_cast<std::size_t>(i)] = static_cast<Index>(zone.coordinates.size());
      zone.coordinates.push_back(
          k == p.rings ? c : Vec3{q.x + s * (c.x - q.x), q.y + s * (c.y - q.y), 0.0});
    }
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i), w = static_cast<std::size_t>((i + 1) % n);
      zone.elements.add(ElementType::Quadrilateral, {previous[u], ring[u], ring[w], previous[w]});
    }
    previous = std::move(ring);
  }
  add_polar_layers(zone, previous, p.radius, p.outer_radius, p.outer_rings, n);
  const double outer = p.outer_rings > 0 ? p.outer_radius : p.radius;
  const std::array<std::string, 1> names{"farfield"};
  detail::assign_patches(zone, names, [&](const Vec3& c) { return classify_circle(c, outer, n); });
  return zone;
}

Zone generate_annulus(const AnnulusParameters& p) {
  require(p.surface_cells >= 3, "annulus", "surface_cells must be >= 3");
  require(p.rings >= 1, "annulus", "rings must be >= 1");
  require(std::isfinite(p.inner_radius) && p.inner_radius > 0.0, "annulus",
          "inner_radius must be > 0");
  require(std::isfinite(p.outer_radius) && p.outer_radius > p.inner_radius, "annulus",
          "outer_radius must be greater than inner_radius");
  const int n = p.surface_cells;
  Zone zone;
  zone.name = "annulus";
  zone.dimension = 2;
  std::vector<Index> first(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    first[static_cast<std::size_t>(i)] = static_cast<Index>(i);
    zone.coordinates.push_back(circle_point(p.inner_radius, i, n));
  }
  add_polar_layers(zone, first, p.inner_radius, p.outer_radius, p.rings, n);
  const std::array<std::string, 2> names{"inner", "outer"};
  detail::assign_patches(zone, names, [&](const Vec3& c) {
    if (classify_circle(c, p.inner_radius, n) == 0) return 0;
    return classify_circle(c, p.outer_radius, n) == 0 ? 1 : -1;
  });
  return zone;
}

}  // namespace redyn::mesh
