// Wall loads of overlapping grids that split one wall (chimera/shared_wall_loads.hpp): the
// weighted boundary dual faces of both grids add up to the union of the two walls, so the
// piece both hold counts once; grids whose walls do not meet keep weight 1.
#include "chimera/shared_wall_loads.hpp"
#include "chimera_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>

using namespace redyn;
using namespace redyn::chimera::test;

namespace {

/// sum over the wall entries of w_b |n_b| (w = 1 when `weight` is empty).
template <class View>
double weighted_wall_measure(const mesh::PreparedZone& z, const mesh::DeviceMesh<2, Space>& m,
                             const View& weight) {
  const auto normals = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.boundary_normals);
  const auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), weight);
  std::size_t p = 0;
  while (z.metrics.patches[p].name != "wall") ++p;
  double sum = 0.0;
  for (Index b = m.boundary_patch_offsets(p); b < m.boundary_patch_offsets(p + 1); ++b) {
    sum += (w.extent(0) > 0 ? w(b) : 1.0) * std::hypot(normals(b, 0), normals(b, 1));
  }
  return sum;
}

}  // namespace

TEST_CASE("overlapping grids that split a wall count the common piece once", "[unit]") {
  // The Mach 20 ramp's two classical grids: upstream to x = 0.625, downstream from 0.575, both
  // walls on the 40 deg ramp there; 60 and 45 cells along x (non-matching wall points).
  const auto spec = [](const std::string& cut, int nx) {
    return "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=" + std::to_string(nx) +
           ",ny=12,type=quad," + cut + ")";
  };
  const mesh::PreparedZone up = prepared(spec("x_end=0.625", 60));
  const mesh::PreparedZone down = prepared(spec("x_begin=0.575", 45));
  const auto m_up = device<2>(up);
  const auto m_down = device<2>(down);
  auto wall = chimera::build_shared_wall<2, Space>("wall", up, m_up, "wall", down, m_down, "wall");
  REQUIRE(chimera::walls_overlap(wall));
  Kokkos::View<double*, Space::memory_space> w_up("w_up", m_up.boundary_entry_count);
  Kokkos::View<double*, Space::memory_space> w_down("w_down", m_down.boundary_entry_count);
  Kokkos::deep_copy(w_up, 1.0);
  Kokkos::deep_copy(w_down, 1.0);
  chimera::subtract_shared_wall_shares(wall, w_up, w_down);

  const Kokkos::View<double*, Space::memory_space> none;
  const double whole_up = weighted_wall_measure(up, m_up, none);
  const double whole_down = weighted_wall_measure(down, m_down, none);
  const double shared =
      weighted_wall_measure(up, m_up, w_up) + weighted_wall_measure(down, m_down, w_down);
  // The common piece is x in [x_first(down), x_last(up)] on the ramp face (the generator cuts
  // at the grid columns nearest to x_begin and x_end).
  double x_last = -1.0, x_first = 2.0;
  for (const auto& x : up.zone.coordinates) x_last = std::max(x_last, x.x);
  for (const auto& x : down.zone.coordinates) x_first = std::min(x_first, x.x);
  const double common = (x_last - x_first) / std::cos(40.0 * std::acos(-1.0) / 180.0);
  INFO("walls " << whole_up << " + " << whole_down << ", weighted " << shared);
  CHECK(std::abs(shared - (whole_up + whole_down - common)) <= 1e-12);
  // Weights are 1 away from the common piece and 1/2 on the faces it covers whole.
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), w_up);
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m_up.boundary_nodes);
  std::size_t p = 0;
  while (up.metrics.patches[p].name != "wall") ++p;
  int halves = 0;
  for (Index b = m_up.boundary_patch_offsets(p); b < m_up.boundary_patch_offsets(p + 1); ++b) {
    const double x = up.zone.coordinates[nodes(b)].x;
    if (x < x_first - 0.009) CHECK(h(b) == 1.0);
    if (x > x_first + 0.009 && x < x_last - 0.009) {  // the whole dual face (h/2 = 0.0083) inside
      CHECK(h(b) == Approx(0.5).margin(1e-12));
      ++halves;
    }
  }
  CHECK(halves >= 2);
}

TEST_CASE("walls that do not meet share nothing", "[unit]") {
  const mesh::PreparedZone up =
      prepared("ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=40,ny=8,type=quad,x_end=0.5)");
  const mesh::PreparedZone down = prepared(
      "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=40,ny=8,type=quad,x_begin=0.6)");
  const auto m_up = device<2>(up);
  const auto m_down = device<2>(down);
  auto wall = chimera::build_shared_wall<2, Space>("wall", up, m_up, "wall", down, m_down, "wall");
  CHECK_FALSE(chimera::walls_overlap(wall));
}
