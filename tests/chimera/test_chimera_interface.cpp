// The extrapolating (common-surface) Chimera interface: boundary dual-face pieces sum to the
// solver's boundary normals; overlap weights of matching points (one partner, a_j = 1) and of
// displaced, non-matching and rotated (circle, cylinder) points cover every face; eq. (1) merges
// two coincident half cells exactly and conservatively; the sliding-interface fluxes cancel;
// every backend gives the same bits.
#include "chimera/interface_coupling.hpp"
#include "chimera/partner_weights.hpp"
#include "chimera/sliding_interface_flux.hpp"
#include "chimera_test_support.hpp"
#include "kernels/riemann/roe.hpp"

#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <utility>

using namespace redyn::chimera;
using namespace redyn::chimera::test;

namespace {

template <int Dim, class ExecSpace = Space>
struct Pair {
  redyn::mesh::PreparedZone pa, pb;
  redyn::mesh::DeviceMesh<Dim, ExecSpace> ma, mb;
  CommonSurfaceInterface<Dim, ExecSpace> iface;
  Pair(redyn::mesh::PreparedZone a, const std::string& patch_a, redyn::mesh::PreparedZone b,
       const std::string& patch_b)
      : pa(std::move(a)),
        pb(std::move(b)),
        ma(redyn::mesh::make_device_mesh<Dim, ExecSpace>(pa.zone, pa.metrics)),
        mb(redyn::mesh::make_device_mesh<Dim, ExecSpace>(pb.zone, pb.metrics)),
        iface(build_common_surface_interface<Dim, ExecSpace>("test", pa.zone, ma, patch_a, pb.zone,
                                                             mb, patch_b)) {}
  InterfaceReport update() {
    return update_interface_overlap(iface, ma.coordinates, mb.coordinates);
  }
};

template <class View>
auto host(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

/// An independent host copy (host() aliases a host View).
template <class View>
auto snapshot(const View& v) {
  auto h = Kokkos::create_mirror(Kokkos::HostSpace(), v);
  Kokkos::deep_copy(h, v);
  return h;
}

/// Largest |covered_i / l_i - 1| over side-A entries (all) and side-B entries accepted by
/// `inner_b` (coordinates of the node).
template <int Dim, class ExecSpace>
std::pair<double, double> coverage_errors(const Pair<Dim, ExecSpace>& p,
                                          const std::function<bool(const double*)>& inner_b) {
  const auto& c = p.iface;
  const auto ca = host(c.overlap.covered_a);
  const auto la = host(c.side_a.entry_measure);
  const auto cb = host(c.overlap.covered_b);
  const auto lb = host(c.side_b.entry_measure);
  const auto nb = host(c.side_b.entry_nodes);
  const auto xb = host(p.mb.coordinates);
  double ea = 0.0, eb = 0.0;
  for (Index i = 0; i < c.side_a.entry_count; ++i) {
    ea = std::max(ea, std::abs(ca(i) / la(i) - 1));
  }
  for (Index j = 0; j < c.side_b.entry_count; ++j) {
    double x[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < Dim; ++k) {
      x[k] = xb(nb(j), k);
    }
    if (inner_b(x)) {
      eb = std::max(eb, std::abs(cb(j) / lb(j) - 1));
    }
  }
  return {ea, eb};
}

/// The pieces of each entry add up to the solver's boundary dual face of that node.
template <int Dim, class ExecSpace>
void require_pieces_match_boundary_normals(const redyn::mesh::PreparedZone& p,
                                           const InterfaceSide<Dim, ExecSpace>& side) {
  const auto& patch = p.metrics.patches.at(side.patch_index);
  const auto offsets = host(side.entry_piece_offsets);
  const auto av = host(side.piece_area_vector);
  const auto nodes = host(side.entry_nodes);
  REQUIRE(static_cast<std::size_t>(side.entry_count) == patch.nodes.size());
  for (Index e = 0; e < side.entry_count; ++e) {
    CHECK(nodes(e) == patch.nodes[e]);
    double s[3] = {0.0, 0.0, 0.0};
    for (Index q = offsets(e); q < offsets(e + 1); ++q) {
      for (int k = 0; k < Dim; ++k) {
        s[k] += av(q, k);
      }
    }
    const double n[3] = {patch.normals[e].x, patch.normals[e].y, patch.normals[e].z};
    const double scale = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < Dim; ++k) {
      CHECK(std::abs(s[k] - n[k]) <= 1e-13 * scale);
    }
  }
}

template <int Dim, class ExecSpace>
void require_matching_partners(const Pair<Dim, ExecSpace>& p) {
  const PartnerWeights w = partner_weights(p.iface);
  for (const auto& m : w.side_a) {
    REQUIRE(m.size() == 1);
    CHECK(std::abs(m.front().second - 1.0) <= 1e-12);
  }
  for (const auto& m : w.side_b) {
    REQUIRE(m.size() == 1);
    CHECK(std::abs(m.front().second - 1.0) <= 1e-12);
  }
}

const auto everywhere = [](const double*) { return true; };

}  // namespace

TEST_CASE("interface pieces add up to the boundary dual faces", "[unit]") {
  const Pair<2> p2(prepared("rectangle(nx=6,ny=5,type=mixed)"), "xmax",
                   prepared("rectangle(x0=1,x1=2,nx=4,ny=5)"), "xmin");
  require_pieces_match_boundary_normals(p2.pa, p2.iface.side_a);
  const Pair<3> p3(prepared("box(nx=3,ny=4,nz=5,type=mixed)"), "xmax",
                   prepared("box(x0=1,x1=2,nx=3,ny=4,nz=5,type=tet)"), "xmin");
  require_pieces_match_boundary_normals(p3.pa, p3.iface.side_a);
  require_pieces_match_boundary_normals(p3.pb, p3.iface.side_b);
}

TEST_CASE("matching points have one partner with a_j = 1", "[unit]") {
  Pair<2> p2(prepared("rectangle(nx=6,ny=7,type=tri)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=7)"), "xmin");
  const InterfaceReport r2 = p2.update();
  CHECK(r2.unpartnered_a == 0);
  CHECK(r2.unpartnered_b == 0);
  CHECK(std::abs(r2.coverage_a - 1.0) <= 1e-13);
  CHECK(std::abs(r2.coverage_b - 1.0) <= 1e-13);
  require_matching_partners(p2);
  Pair<3> p3(prepared("box(nx=3,ny=4,nz=5,type=hex)"), "xmax",
             prepared("box(x0=1,x1=2,nx=2,ny=4,nz=5,type=prism)"), "xmin");
  p3.update();
  require_matching_partners(p3);
  // Coordinates moved together (translation + rotation): still matching.
  move_device_coordinates(p3.ma, rotate_z(0.4, 0.3, -0.2, 0.1));
  move_device_coordinates(p3.mb, rotate_z(0.4, 0.3, -0.2, 0.1));
  p3.update();
  require_matching_partners(p3);
}

TEST_CASE("overlaps of displaced and non-matching points cover every face", "[unit]") {
  const double h = 1.0 / 8;
  SECTION("2-D: shifted by 0.3 of a face, and a different spacing") {
    for (const std::string b : {"rectangle(x0=1,x1=2,nx=3,ny=9,y0=-0.0875,y1=1.0375)",
                                "rectangle(x0=1,x1=2,nx=3,ny=13,y0=-0.05,y1=1.05,type=tri)"}) {
      Pair<2> p(prepared("rectangle(nx=8,ny=8,type=mixed)"), "xmax", prepared(b), "xmin");
      const InterfaceReport r = p.update();
      INFO(b);
      CHECK(r.unpartnered_a == 0);
      const auto [ea, eb] = coverage_errors(
          p, [&](const double* x) { return x[1] > 1.5 * h && x[1] < 1.0 - 1.5 * h; });
      CHECK(ea <= 1e-13);
      CHECK(eb <= 1e-13);
      CHECK(r.coverage_b < 1.0);  // side B reaches beyond side A
    }
  }
  SECTION("3-D: shifted in y and z, hexahedra against tetrahedra and prisms") {
    for (const std::string b : {"box(x0=1,x1=2,nx=2,ny=5,nz=5,y0=-0.075,y1=1.175,z0=-0.1,"
                                "z1=1.15,type=hex)",
                                "box(x0=1,x1=2,nx=2,ny=7,nz=6,y0=-0.1,y1=1.1,z0=-0.05,z1=1.05,"
                                "type=tet)",
                                "box(x0=1,x1=2,nx=2,ny=5,nz=7,y0=-0.1,y1=1.1,z0=-0.05,z1=1.05,"
                                "type=prism)"}) {
      Pair<3> p(prepared("box(nx=4,ny=4,nz=4,type=mixed)"), "xmax", prepared(b), "xmin");
      const InterfaceReport r = p.update();
      INFO(b);
      CHECK(r.unpartnered_a == 0);
      const auto [ea, eb] = coverage_errors(
          p, [&](const double* x) { return x[1] > 0.3 && x[1] < 0.7 && x[2] > 0.3 && x[2] < 0.7; });
      CHECK(ea <= 1e-13);
      CHECK(eb <= 1e-13);
    }
  }
}

TEST_CASE("a rotated inner grid on a circle and a cylinder gets new, covering overlaps", "[unit]") {
  const double pi = std::acos(-1.0);
  SECTION("2-D annuli meeting on r = 1") {
    Pair<2> p(redyn::mesh::prepare_zone(annulus(0.5, 1.0, 48, 4), "inner annulus"), "outer",
              redyn::mesh::prepare_zone(annulus(1.0, 2.0, 40, 4), "outer annulus"), "inner");
    for (const double turn : {0.0, 0.37, 1.2}) {
      move_device_coordinates(p.ma, rotate_z(turn * 2 * pi / 48));
      const InterfaceReport r = p.update();
      INFO("turn " << turn);
      CHECK(r.unpartnered_a == 0);
      CHECK(r.unpartnered_b == 0);
      const auto [ea, eb] = coverage_errors(p, everywhere);
      CHECK(ea <= 1e-12);
      // Side B measured on side A's chords: 1 - cos of the angle between them, O((h / R)^2).
      CHECK(eb <= 0.5 * std::pow(2 * pi / 40, 2));
    }
  }
  SECTION("3-D cylindrical shells meeting on r = 1, rotated about the axis") {
    Pair<3> p(redyn::mesh::prepare_zone(cylindrical_shell(0.5, 1.0, 1.0, 36, 2, 5), "inner"),
              "outer", redyn::mesh::prepare_zone(cylindrical_shell(1.0, 2.0, 1.0, 30, 2, 4), "out"),
              "inner");
    for (const double turn : {0.0, 0.41}) {
      move_device_coordinates(p.ma, rotate_z(turn * 2 * pi / 36));
      const InterfaceReport r = p.update();
      INFO("turn " << turn);
      CHECK(r.unpartnered_a == 0);
      const auto [ea, eb] = coverage_errors(p, everywhere);
      CHECK(ea <= 1e-12);
      CHECK(eb <= 5e-3);
    }
  }
}

namespace {

/// Random positive states on both grids.
template <int Dim, class ExecSpace>
Kokkos::View<double* [Dim + 2], typename ExecSpace::memory_space> random_state(
    const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m, unsigned seed) {
  Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space> w("test::w", m.node_count);
  auto h = Kokkos::create_mirror_view(w);
  std::mt19937 rng(seed);
  for (Index i = 0; i < m.node_count; ++i) {
    for (int k = 0; k < Dim + 2; ++k) {
      h(i, k) = 1.0 + static_cast<double>(rng()) / 4294967295.0;
    }
  }
  Kokkos::deep_copy(w, h);
  return w;
}

}  // namespace

namespace {

/// eq. (1) on matching points: both get the merged cell's average; nothing else changes; the
/// conserved totals are unchanged.
template <int Dim>
void require_merged_average(Pair<Dim>& p) {
  constexpr int nvar = Dim + 2;
  p.update();
  const auto wa = random_state(p.ma, 1), wb = random_state(p.mb, 2);
  const auto wa0 = snapshot(wa), wb0 = snapshot(wb);
  const InterfaceReport r = couple_interface(p.iface, p.ma, wa, p.mb, wb);
  const auto wa1 = host(wa), wb1 = host(wb);
  const auto va = host(p.ma.dual_volumes), vb = host(p.mb.dual_volumes);
  const PartnerWeights w = partner_weights(p.iface);
  const auto na = host(p.iface.side_a.entry_nodes), nb = host(p.iface.side_b.entry_nodes);
  std::vector<bool> on(p.ma.node_count, false);
  for (Index i = 0; i < p.iface.side_a.entry_count; ++i) {
    REQUIRE(w.side_a[i].size() == 1);
    const Index j = w.side_a[i].front().first;
    const Index ni = na(i), nj = nb(j);
    on[ni] = true;
    for (int k = 0; k < nvar; ++k) {
      const double merged = (wa0(ni, k) * va(ni) + wb0(nj, k) * vb(nj)) / (va(ni) + vb(nj));
      CHECK(std::abs(wa1(ni, k) - merged) <= 1e-14 * merged);
      CHECK(std::abs(wb1(nj, k) - merged) <= 1e-14 * merged);
    }
  }
  for (Index n = 0; n < p.ma.node_count; ++n) {
    if (!on[n]) {
      for (int k = 0; k < nvar; ++k) {
        CHECK(wa1(n, k) == wa0(n, k));
      }
    }
  }
  for (int k = 0; k < nvar; ++k) {
    CHECK(std::abs(r.defect[k]) <= 1e-14 * r.conserved_before[k]);
  }
}

}  // namespace

TEST_CASE("eq. (1) merges coincident half cells into the whole cell's average", "[unit]") {
  Pair<2> p2(prepared("rectangle(nx=6,ny=7,type=mixed)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=7,type=tri)"), "xmin");
  require_merged_average(p2);
  Pair<3> p3(prepared("box(nx=3,ny=4,nz=5,type=prism)"), "xmax",
             prepared("box(x0=1,x1=2,nx=2,ny=4,nz=5,type=hex)"), "xmin");
  require_merged_average(p3);
}

namespace {

/// Adds the sliding-interface fluxes of random states and checks that the contributions of the
/// two grids cancel; then couples random states by eq. (1) and returns the report.
template <int Dim>
InterfaceReport check_sliding_fluxes(Pair<Dim>& p) {
  const redyn::kernels::IdealGas gas;
  const redyn::kernels::RoeFlux roe;
  p.update();
  const auto qa = random_state(p.ma, 3), qb = random_state(p.mb, 4);
  using ResidualView = Kokkos::View<double * [Dim + 2], Space::memory_space>;
  ResidualView ra("ra", p.ma.node_count), rb("rb", p.mb.node_count);
  Kokkos::View<double*, Space::memory_space> no_speed;
  add_sliding_interface_fluxes(p.iface, qa, qb, roe, gas, no_speed, ra, rb);
  const auto ha = host(ra), hb = host(rb);
  for (int k = 0; k < Dim + 2; ++k) {
    double sum = 0.0, scale = 0.0;
    for (Index n = 0; n < p.ma.node_count; ++n) {
      sum += ha(n, k);
      scale += std::abs(ha(n, k));
    }
    for (Index n = 0; n < p.mb.node_count; ++n) {
      sum += hb(n, k);
    }
    CHECK(scale > 0.0);
    CHECK(std::abs(sum) <= 1e-14 * scale);
  }
  const auto wa = random_state(p.ma, 5), wb = random_state(p.mb, 6);
  return couple_interface(p.iface, p.ma, wa, p.mb, wb);
}

}  // namespace

TEST_CASE("points without partners keep their extrapolated state and are reported", "[unit]") {
  // Side B reaches two faces beyond side A at each end: 2 + 2 side-B points see nothing.
  Pair<2> p(prepared("rectangle(nx=8,ny=8)"), "xmax",
            prepared("rectangle(x0=1,x1=2,nx=3,ny=12,y0=-0.25,y1=1.25)"), "xmin");
  const InterfaceReport geometry = p.update();
  CHECK(geometry.unpartnered_a == 0);
  CHECK(geometry.unpartnered_b == 4);
  const auto wa = random_state(p.ma, 1), wb = random_state(p.mb, 2);
  const auto wb0 = snapshot(wb);
  const InterfaceReport r = couple_interface(p.iface, p.ma, wa, p.mb, wb);
  CHECK(r.unpartnered_b == 4);
  const auto wb1 = host(wb);
  const auto nb = host(p.iface.side_b.entry_nodes);
  const auto xb = host(p.mb.coordinates);
  Index unchanged = 0;
  for (Index j = 0; j < p.iface.side_b.entry_count; ++j) {
    const Index n = nb(j);
    const bool outside = xb(n, 1) < -0.1 || xb(n, 1) > 1.1;
    bool same = true;
    for (int k = 0; k < 4; ++k) {
      same = same && wb1(n, k) == wb0(n, k);
    }
    CHECK(same == outside);
    unchanged += same;
  }
  CHECK(unchanged == 4);
}

TEST_CASE("eq. (1) with displaced points is measured; sliding-interface fluxes cancel", "[unit]") {
  Pair<2> coincident(prepared("rectangle(nx=6,ny=7)"), "xmax",
                     prepared("rectangle(x0=1,x1=2,nx=3,ny=7)"), "xmin");
  const InterfaceReport rc = check_sliding_fluxes(coincident);
  CHECK(std::abs(rc.defect[0]) <= 1e-14 * rc.conserved_before[0]);
  Pair<2> displaced(prepared("rectangle(nx=8,ny=8)"), "xmax",
                    prepared("rectangle(x0=1,x1=2,nx=3,ny=9,y0=-0.0875,y1=1.0375)"), "xmin");
  const InterfaceReport rd = check_sliding_fluxes(displaced);
  CHECK(std::abs(rd.defect[0]) > 1e-6 * rd.conserved_before[0]);
  Pair<3> displaced3(prepared("box(nx=4,ny=4,nz=4,type=mixed)"), "xmax",
                     prepared("box(x0=1,x1=2,nx=2,ny=7,nz=6,y0=-0.1,y1=1.1,z0=-0.05,z1=1.05,"
                              "type=tet)"),
                     "xmin");
  check_sliding_fluxes(displaced3);
}

namespace {

template <class View>
void append(std::vector<double>& out, const View& view) {
  const auto h = host(view);
  for (std::size_t i = 0; i < h.span(); ++i) {
    out.push_back(static_cast<double>(h.data()[i]));
  }
}

/// Sub-faces, side-B lists, coverage and coupled states of a rotated circle (2-D) or a
/// displaced mixed/tetrahedral surface (3-D).
template <int Dim, class ExecSpace>
std::vector<double> interface_bits() {
  const double pi = std::acos(-1.0);
  Pair<Dim, ExecSpace> p =
      Dim == 2
          ? Pair<Dim, ExecSpace>(redyn::mesh::prepare_zone(annulus(0.5, 1.0, 48, 4), "a"), "outer",
                                 redyn::mesh::prepare_zone(annulus(1.0, 2.0, 40, 4), "b"), "inner")
          : Pair<Dim, ExecSpace>(prepared("box(nx=5,ny=5,nz=5,type=mixed)"), "xmax",
                                 prepared("box(x0=1,x1=2,nx=2,ny=7,nz=6,y0=-0.1,y1=1.1,"
                                          "z0=-0.05,z1=1.05,type=tet)"),
                                 "xmin");
  if (Dim == 2) {
    move_device_coordinates(p.ma, rotate_z(0.37 * 2 * pi / 48));
  }
  p.update();
  std::vector<double> out;
  const Index n = p.iface.overlap.sub_face_count;
  const auto sub = std::make_pair(Index(0), n);
  append(out, Kokkos::subview(p.iface.overlap.sub_entry_b, sub));
  append(out, Kokkos::subview(p.iface.overlap.sub_area, sub));
  append(out, Kokkos::subview(p.iface.overlap.sub_centroid, sub, Kokkos::ALL));
  append(out, p.iface.overlap.by_b);
  append(out, p.iface.overlap.covered_b);
  using StateView = Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space>;
  StateView wa("wa", p.ma.node_count), wb("wb", p.mb.node_count);
  Kokkos::deep_copy(wa, host(random_state(p.ma, 8)));
  Kokkos::deep_copy(wb, host(random_state(p.mb, 9)));
  const InterfaceReport r = couple_interface(p.iface, p.ma, wa, p.mb, wb);
  append(out, wa);
  append(out, wb);
  out.insert(out.end(), r.defect.begin(), r.defect.end());
  // Partner states carried by (random) gradients, both options.
  using Gradients = Kokkos::View<double * [Dim + 2][Dim], typename ExecSpace::memory_space>;
  const auto gradients = [](Index count, unsigned seed) {
    Gradients g("test::g", count);
    auto h = Kokkos::create_mirror_view(g);
    std::mt19937 rng(seed);
    for (Index i = 0; i < count; ++i) {
      for (int v = 0; v < Dim + 2; ++v) {
        for (int d = 0; d < Dim; ++d) {
          h(i, v, d) = static_cast<double>(rng()) / 4294967295.0 - 0.5;
        }
      }
    }
    Kokkos::deep_copy(g, h);
    return g;
  };
  PartnerGradients<Dim, ExecSpace> g;
  g.gradient_a = gradients(p.ma.node_count, 10);
  g.gradient_b = gradients(p.mb.node_count, 11);
  g.limiter_a = random_state(p.ma, 12);
  g.limiter_b = random_state(p.mb, 13);
  for (const PartnerStates mode : {PartnerStates::Gradient, PartnerStates::MeanGradient}) {
    g.mode = mode;
    Kokkos::deep_copy(wa, host(random_state(p.ma, 8)));
    Kokkos::deep_copy(wb, host(random_state(p.mb, 9)));
    couple_interface(p.iface, p.ma, wa, p.mb, wb, g);
    append(out, wa);
    append(out, wb);
  }
  return out;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("overlap weights and coupling are bitwise identical on every backend",
                        "[unit]", redyn::EnabledExecutionSpaces) {
  using Reference = std::tuple_element_t<0, redyn::EnabledExecutionSpaces>;
  const std::vector<double> r2 = interface_bits<2, Reference>();
  const std::vector<double> t2 = interface_bits<2, TestType>();
  const std::vector<double> r3 = interface_bits<3, Reference>();
  const std::vector<double> t3 = interface_bits<3, TestType>();
  REQUIRE(r2.size() == t2.size());
  REQUIRE(r3.size() == t3.size());
  CHECK(std::memcmp(r2.data(), t2.data(), r2.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(r3.data(), t3.data(), r3.size() * sizeof(double)) == 0);
}

namespace {

/// Residual of a uniform state from the interface alone (sliding fluxes, plus the closure
/// fluxes if asked), minus the exact flux through each entry's own boundary face, F(q; n_e, w_e):
/// the largest difference relative to |F| |n_e| over both sides, and the closure's net flux.
template <int Dim>
std::pair<double, double> uniform_closure_error(Pair<Dim>& p, bool closure,
                                                const SideMotion& motion_a) {
  using redyn::kernels::Conservative;
  using redyn::kernels::Primitive;
  using redyn::kernels::Vector;
  const redyn::kernels::IdealGas gas;
  const redyn::kernels::RoeFlux roe;
  p.update();
  using StateView = Kokkos::View<double * [Dim + 2], Space::memory_space>;
  Primitive<Dim> q;
  q.rho = 1.1;
  q.u[0] = 0.6;
  q.u[1] = -0.25;
  q.p = 0.8;
  StateView qa("qa", p.ma.node_count), qb("qb", p.mb.node_count);
  for (const auto& v : {qa, qb}) {
    auto h = Kokkos::create_mirror_view(v);
    for (Index n = 0; n < static_cast<Index>(v.extent(0)); ++n) {
      h(n, 0) = q.rho;
      h(n, 1) = q.u[0];
      h(n, 2) = q.u[1];
      h(n, 3) = q.p;
    }
    Kokkos::deep_copy(v, h);
  }
  Kokkos::View<double*, Space::memory_space> speeds("speeds", p.iface.overlap.sub_face_count);
  if (motion_a.moving) {
    compute_sub_face_speeds(p.iface, motion_a.motion, speeds);
  } else {
    speeds = Kokkos::View<double*, Space::memory_space>();
  }
  StateView ra("ra", p.ma.node_count), rb("rb", p.mb.node_count);
  add_sliding_interface_fluxes(p.iface, qa, qb, roe, gas, speeds, ra, rb);
  std::array<double, Dim + 2> net{};
  if (closure) {
    net =
        add_interface_closure_fluxes(p.iface, qa, qb, gas, speeds, motion_a, SideMotion{}, ra, rb);
  }
  double worst = 0.0;
  for (int side = 0; side < 2; ++side) {
    const auto& s = side == 0 ? p.iface.side_a : p.iface.side_b;
    const auto r = host(side == 0 ? ra : rb);
    const auto nodes = host(s.entry_nodes);
    const auto offsets = host(s.entry_piece_offsets);
    const auto area = host(s.piece_area_vector);
    const auto centroid = host(s.piece_centroid);
    for (Index e = 0; e < s.entry_count; ++e) {
      Vector<Dim> n;
      n[0] = n[1] = 0.0;
      double w = 0.0;
      for (Index k = offsets(e); k < offsets(e + 1); ++k) {
        n[0] += area(k, 0);
        n[1] += area(k, 1);
        if (side == 0 && motion_a.moving) {
          // v = omega x (x - centre) about z.
          const double om = motion_a.motion.omega[2];
          const double rx = centroid(k, 0) - motion_a.motion.centre[0];
          const double ry = centroid(k, 1) - motion_a.motion.centre[1];
          w += area(k, 0) * (-om * ry) + area(k, 1) * (om * rx);
        }
      }
      const Conservative<Dim> f = redyn::kernels::euler_flux(q, n, gas, w);
      const double exact[4] = {f.rho, f.m[0], f.m[1], f.E};
      const double scale = std::hypot(n[0], n[1]) * 2.0;
      for (int k = 0; k < 4; ++k) {
        worst = std::max(worst, std::abs(r(nodes(e), k) - exact[k]) / scale);
      }
    }
  }
  return {worst, std::abs(net[0]) + std::abs(net[1]) + std::abs(net[2]) + std::abs(net[3])};
}

}  // namespace

TEST_CASE("closure fluxes make the conservative interface free-stream preserving on a circle",
          "[unit]") {
  const double pi = std::acos(-1.0);
  // Non-matching points on the circle r = 1 (48 against 40 faces), the inner annulus turned.
  Pair<2> p(redyn::mesh::prepare_zone(annulus(0.5, 1.0, 48, 4), "inner annulus"), "outer",
            redyn::mesh::prepare_zone(annulus(1.0, 2.0, 40, 4), "outer annulus"), "inner");
  move_device_coordinates(p.ma, rotate_z(0.37 * 2 * pi / 48));
  // Without the closure side B's sub-faces miss an O(h/R) part of its boundary faces.
  const auto [open_error, open_net] = uniform_closure_error(p, false, SideMotion{});
  CHECK(open_error > 1e-3);
  CHECK(open_net == 0.0);
  const auto [error, net] = uniform_closure_error(p, true, SideMotion{});
  CHECK(error <= 1e-13);
  // A closed surface: the closure's net flux of a uniform state is zero.
  CHECK(net <= 1e-13);
  // The inner grid rotating about the centre: sub-face speeds and the side's swept faces.
  SideMotion rotating;
  rotating.moving = true;
  rotating.motion.omega[2] = 0.7;
  const auto [moving_error, moving_net] = uniform_closure_error(p, true, rotating);
  CHECK(moving_error <= 1e-13);
  CHECK(moving_net <= 1e-13);
  // Coincident straight sides: the closure adds nothing.
  Pair<2> coincident(prepared("rectangle(nx=6,ny=7)"), "xmax",
                     prepared("rectangle(x0=1,x1=2,nx=3,ny=7)"), "xmin");
  const auto [c_open, c_net0] = uniform_closure_error(coincident, false, SideMotion{});
  CHECK(c_open <= 1e-13);
  CHECK(c_net0 == 0.0);
  const auto [c_error, c_net] = uniform_closure_error(coincident, true, SideMotion{});
  CHECK(c_error <= 1e-13);
  CHECK(c_net <= 1e-14);
}

TEST_CASE("the fused conservative interface fluxes are the sliding and closure fluxes bit for bit",
          "[unit]") {
  const double pi = std::acos(-1.0);
  const redyn::kernels::IdealGas gas;
  const redyn::kernels::RoeFlux roe;
  // Non-matching points on a circle, the inner annulus turned and rotating (side A moving).
  Pair<2> p(redyn::mesh::prepare_zone(annulus(0.5, 1.0, 48, 4), "inner annulus"), "outer",
            redyn::mesh::prepare_zone(annulus(1.0, 2.0, 40, 4), "outer annulus"), "inner");
  move_device_coordinates(p.ma, rotate_z(0.37 * 2 * pi / 48));
  p.update();
  SideMotion rotating;
  rotating.moving = true;
  rotating.motion.omega[2] = 0.7;
  using StateView = Kokkos::View<double* [4], Space::memory_space>;
  // Varying states and a non-zero starting residual, so that every addition shows.
  const auto fill = [](const StateView& v, double offset) {
    auto h = Kokkos::create_mirror_view(v);
    for (Index n = 0; n < static_cast<Index>(v.extent(0)); ++n) {
      const double t = 0.37 * n + offset;
      h(n, 0) = 1.0 + 0.1 * std::sin(t);
      h(n, 1) = 0.5 + 0.2 * std::cos(1.3 * t);
      h(n, 2) = -0.2 + 0.1 * std::sin(2.1 * t);
      h(n, 3) = 0.8 + 0.05 * std::cos(0.7 * t);
    }
    Kokkos::deep_copy(v, h);
  };
  StateView qa("qa", p.ma.node_count), qb("qb", p.mb.node_count);
  fill(qa, 0.0);
  fill(qb, 1.0);
  Kokkos::View<double*, Space::memory_space> speeds("speeds", p.iface.overlap.sub_face_count);
  compute_sub_face_speeds(p.iface, rotating.motion, speeds);
  StateView ra1("ra1", p.ma.node_count), rb1("rb1", p.mb.node_count);
  StateView ra2("ra2", p.ma.node_count), rb2("rb2", p.mb.node_count);
  for (const auto& r : {ra1, ra2}) fill(r, 2.0);
  for (const auto& r : {rb1, rb2}) fill(r, 3.0);
  add_sliding_interface_fluxes(p.iface, qa, qb, roe, gas, speeds, ra1, rb1);
  const auto net1 =
      add_interface_closure_fluxes(p.iface, qa, qb, gas, speeds, rotating, SideMotion{}, ra1, rb1);
  const auto net2 = add_conservative_interface_fluxes(p.iface, qa, qb, roe, gas, speeds, rotating,
                                                      SideMotion{}, ra2, rb2);
  const auto a1 = host(ra1), a2 = host(ra2), b1 = host(rb1), b2 = host(rb2);
  CHECK(std::memcmp(a1.data(), a2.data(), a1.span() * sizeof(double)) == 0);
  CHECK(std::memcmp(b1.data(), b2.data(), b1.span() * sizeof(double)) == 0);
  CHECK(std::memcmp(net1.data(), net2.data(), net1.size() * sizeof(double)) == 0);
  CHECK(net1[0] != 0.0);
}

namespace {

template <int Dim>
using GradientView = Kokkos::View<double * [Dim + 2][Dim], Space::memory_space>;
template <int Dim>
using StateOf = Kokkos::View<double * [Dim + 2], Space::memory_space>;

/// A field linear in space in the primitive variables: states (conservative), gradients (the
/// exact constant ones) and limiter factors 1 on every node of `m`.
/// With `conservative` the conservative variables are linear instead (rows: rho, m, E) and the
/// gradients are the primitive ones of that field at each node.
template <int Dim>
void linear_field(const redyn::mesh::DeviceMesh<Dim, Space>& m, const StateOf<Dim>& w,
                  const GradientView<Dim>& g, const StateOf<Dim>& phi, bool conservative = false) {
  constexpr int nvar = Dim + 2;
  // P_v(x) = base_v + sum_d slope_vd x_d: rho, u, (w), p all positive on [0, 2] x [-0.1, 1.1]^2.
  const double base[5] = {1.0, 0.3, 0.1, -0.2, 1.0};
  const double slope[5][3] = {
      {0.2, 0.1, -0.15}, {-0.1, 0.2, 0.05}, {0.05, -0.15, 0.1}, {0.1, 0.05, -0.2}, {0.1, 0.3, 0.2}};
  const auto x = host(m.coordinates);
  auto hw = Kokkos::create_mirror_view(w);
  auto hg = Kokkos::create_mirror_view(g);
  auto hp = Kokkos::create_mirror_view(phi);
  const redyn::kernels::IdealGas gas;
  for (Index n = 0; n < m.node_count; ++n) {
    double p[nvar];
    for (int v = 0; v < nvar; ++v) {
      const int row = v == nvar - 1 ? 4 : v;
      p[v] = base[row];
      for (int d = 0; d < Dim; ++d) {
        p[v] += slope[row][d] * x(n, d);
        hg(n, v, d) = slope[row][d];
      }
      hp(n, v) = 1.0;
    }
    if (conservative) {
      // W = (rho, rho u, E) linear (E = p / (gamma - 1) + ... from the rows above, scaled up to
      // keep the pressure positive); primitive gradients by the chain rule at the node.
      p[nvar - 1] = 3.0 * p[nvar - 1];
      const double rho = p[0];
      double u[Dim], u2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        u[d] = p[1 + d] / rho;
        u2 += u[d] * u[d];
      }
      for (int d = 0; d < Dim; ++d) {
        const double drho = hg(n, 0, d);
        double dp = 3.0 * hg(n, nvar - 1, d) + 0.5 * u2 * drho;
        for (int c = 0; c < Dim; ++c) {
          const double dm = hg(n, 1 + c, d);
          hg(n, 1 + c, d) = (dm - u[c] * drho) / rho;
          dp -= u[c] * dm;
        }
        hg(n, nvar - 1, d) = (gas.gamma - 1.0) * dp;
      }
      for (int k = 0; k < nvar; ++k) {
        hw(n, k) = p[k];
      }
      continue;
    }
    redyn::kernels::Primitive<Dim> q;
    q.rho = p[0];
    for (int d = 0; d < Dim; ++d) {
      q.u[d] = p[1 + d];
    }
    q.p = p[nvar - 1];
    const auto c = redyn::kernels::to_conservative(q, gas);
    hw(n, 0) = c.rho;
    for (int d = 0; d < Dim; ++d) {
      hw(n, 1 + d) = c.m[d];
    }
    hw(n, nvar - 1) = c.E;
  }
  Kokkos::deep_copy(w, hw);
  Kokkos::deep_copy(g, hg);
  Kokkos::deep_copy(phi, hp);
}

/// Largest |W_after - W_before| over both sides' interface nodes, per variable relative to its
/// largest |W_before| there.
template <int Dim, class Host>
double largest_change(const Pair<Dim>& p, const Host& a0, const StateOf<Dim>& wa, const Host& b0,
                      const StateOf<Dim>& wb) {
  const auto a1 = host(wa), b1 = host(wb);
  const auto na = host(p.iface.side_a.entry_nodes), nb = host(p.iface.side_b.entry_nodes);
  double scale[Dim + 2] = {}, change[Dim + 2] = {};
  for (int k = 0; k < Dim + 2; ++k) {
    for (Index e = 0; e < p.iface.side_a.entry_count; ++e) {
      scale[k] = std::max(scale[k], std::abs(a0(na(e), k)));
      change[k] = std::max(change[k], std::abs(a1(na(e), k) - a0(na(e), k)));
    }
    for (Index e = 0; e < p.iface.side_b.entry_count; ++e) {
      scale[k] = std::max(scale[k], std::abs(b0(nb(e), k)));
      change[k] = std::max(change[k], std::abs(b1(nb(e), k) - b0(nb(e), k)));
    }
  }
  double worst = 0.0;
  for (int k = 0; k < Dim + 2; ++k) {
    worst = std::max(worst, change[k] / scale[k]);
  }
  return worst;
}

/// A linear field on both sides of a non-matching interface: with partner states carried by
/// their (exact) gradients eq. (1) keeps every interface node's state; with nodal partner
/// states (the paper's eq. (1)) it does not. Returns {carried, nodal} largest changes.
/// PartnerStates::Gradient is exact for a field linear in the primitive variables, MeanGradient
/// for one linear in the conservative variables.
template <int Dim>
std::pair<double, double> linear_field_changes(Pair<Dim>& p,
                                               PartnerStates mode = PartnerStates::Gradient) {
  p.update();
  StateOf<Dim> wa("wa", p.ma.node_count), wb("wb", p.mb.node_count);
  StateOf<Dim> pa("pa", p.ma.node_count), pb("pb", p.mb.node_count);
  GradientView<Dim> ga("ga", p.ma.node_count), gb("gb", p.mb.node_count);
  const bool conservative = mode == PartnerStates::MeanGradient;
  linear_field<Dim>(p.ma, wa, ga, pa, conservative);
  linear_field<Dim>(p.mb, wb, gb, pb, conservative);
  const auto a0 = snapshot(wa), b0 = snapshot(wb);
  PartnerGradients<Dim, Space> g;
  g.mode = mode;
  g.gradient_a = ga;
  g.gradient_b = gb;
  g.limiter_a = pa;
  g.limiter_b = pb;
  couple_interface(p.iface, p.ma, wa, p.mb, wb, g);
  const double carried = largest_change<Dim>(p, a0, wa, b0, wb);
  Kokkos::deep_copy(wa, a0);
  Kokkos::deep_copy(wb, b0);
  couple_interface(p.iface, p.ma, wa, p.mb, wb);
  const double nodal = largest_change<Dim>(p, a0, wa, b0, wb);
  return {carried, nodal};
}

template <int Dim>
GradientView<Dim> random_gradient(const redyn::mesh::DeviceMesh<Dim, Space>& m, unsigned seed,
                                  double scale) {
  GradientView<Dim> g("test::g", m.node_count);
  auto h = Kokkos::create_mirror_view(g);
  std::mt19937 rng(seed);
  for (Index i = 0; i < m.node_count; ++i) {
    for (int v = 0; v < Dim + 2; ++v) {
      for (int d = 0; d < Dim; ++d) {
        h(i, v, d) = scale * (static_cast<double>(rng()) / 4294967295.0 - 0.5);
      }
    }
  }
  Kokkos::deep_copy(g, h);
  return g;
}

/// Random states coupled with carried partner states (gradients `ga`, `gb`, random limiter
/// factors) and with nodal ones: whether the results are the same bits.
template <int Dim>
bool carried_equals_nodal(Pair<Dim>& p, const GradientView<Dim>& ga, const GradientView<Dim>& gb,
                          PartnerStates mode = PartnerStates::Gradient) {
  p.update();
  const auto wa = random_state(p.ma, 11), wb = random_state(p.mb, 12);
  const auto a0 = snapshot(wa), b0 = snapshot(wb);
  PartnerGradients<Dim, Space> g;
  g.mode = mode;
  g.gradient_a = ga;
  g.gradient_b = gb;
  g.limiter_a = random_state(p.ma, 15);
  g.limiter_b = random_state(p.mb, 16);
  couple_interface(p.iface, p.ma, wa, p.mb, wb, g);
  const auto a1 = snapshot(wa), b1 = snapshot(wb);
  Kokkos::deep_copy(wa, a0);
  Kokkos::deep_copy(wb, b0);
  couple_interface(p.iface, p.ma, wa, p.mb, wb);
  const auto a2 = host(wa), b2 = host(wb);
  return std::memcmp(a1.data(), a2.data(), a1.span() * sizeof(double)) == 0 &&
         std::memcmp(b1.data(), b2.data(), b1.span() * sizeof(double)) == 0;
}

/// Whether every side-A interface node has a side-B node at bitwise the same coordinates.
template <int Dim>
bool coincident_coordinates(const Pair<Dim>& p) {
  const auto xa = host(p.ma.coordinates), xb = host(p.mb.coordinates);
  const auto na = host(p.iface.side_a.entry_nodes), nb = host(p.iface.side_b.entry_nodes);
  for (Index i = 0; i < p.iface.side_a.entry_count; ++i) {
    bool found = false;
    for (Index j = 0; j < p.iface.side_b.entry_count && !found; ++j) {
      bool same = true;
      for (int d = 0; d < Dim; ++d) {
        same = same && xa(na(i), d) == xb(nb(j), d);
      }
      found = same;
    }
    if (!found) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("partner states carried by gradients keep a linear field on displaced points", "[unit]") {
  Pair<2> p2(prepared("rectangle(nx=8,ny=8)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=9,y0=-0.0875,y1=1.0375)"), "xmin");
  const auto [carried2, nodal2] = linear_field_changes(p2);
  INFO("2-D: carried " << carried2 << ", nodal " << nodal2);
  CHECK(carried2 <= 1e-14);
  CHECK(nodal2 > 1e-4);
  Pair<3> p3(prepared("box(nx=4,ny=4,nz=4,type=mixed)"), "xmax",
             prepared("box(x0=1,x1=2,nx=2,ny=7,nz=6,y0=-0.1,y1=1.1,z0=-0.05,z1=1.05,type=tet)"),
             "xmin");
  const auto [carried3, nodal3] = linear_field_changes(p3);
  INFO("3-D: carried " << carried3 << ", nodal " << nodal3);
  CHECK(carried3 <= 1e-14);
  CHECK(nodal3 > 1e-4);
}

TEST_CASE(
    "carried partner states give eq. (1) bit for bit on matching points and when not "
    "positive",
    "[unit]") {
  Pair<2> m2(prepared("rectangle(nx=6,ny=7,type=mixed)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=7,type=tri)"), "xmin");
  REQUIRE(coincident_coordinates(m2));
  CHECK(carried_equals_nodal(m2, random_gradient(m2.ma, 13, 1.0), random_gradient(m2.mb, 14, 1.0)));
  Pair<3> m3(prepared("box(nx=3,ny=4,nz=5,type=prism)"), "xmax",
             prepared("box(x0=1,x1=2,nx=2,ny=4,nz=5,type=hex)"), "xmin");
  REQUIRE(coincident_coordinates(m3));
  CHECK(carried_equals_nodal(m3, random_gradient(m3.ma, 13, 1.0), random_gradient(m3.mb, 14, 1.0)));
  // Displaced points on the line x = 1 (no two coincide): carried states differ from eq. (1);
  // with d rho / dy = +1e6 and d p / dy = -1e6 every carried state has a negative density or
  // pressure (dy != 0 everywhere), and NaN gradients give NaN: all fall back to their nodal
  // state, and the result is eq. (1) bit for bit.
  Pair<2> d2(prepared("rectangle(nx=8,ny=8)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=9,y0=-0.0875,y1=1.0375)"), "xmin");
  CHECK_FALSE(
      carried_equals_nodal(d2, random_gradient(d2.ma, 13, 1.0), random_gradient(d2.mb, 14, 1.0)));
  const auto negative = [](const redyn::mesh::DeviceMesh<2, Space>& m) {
    GradientView<2> g("test::g", m.node_count);
    auto h = Kokkos::create_mirror_view(g);
    for (Index i = 0; i < m.node_count; ++i) {
      h(i, 0, 1) = 1e6;
      h(i, 3, 1) = -1e6;
    }
    Kokkos::deep_copy(g, h);
    return g;
  };
  CHECK(carried_equals_nodal(d2, negative(d2.ma), negative(d2.mb)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GradientView<2> na("test::nan_a", d2.ma.node_count), nb("test::nan_b", d2.mb.node_count);
  Kokkos::deep_copy(na, nan);
  Kokkos::deep_copy(nb, nan);
  CHECK(carried_equals_nodal(d2, na, nb));
}

TEST_CASE(
    "mean-gradient partner states keep a linear field, give eq. (1) on matching points and "
    "conserve where eq. (1) does",
    "[unit]") {
  Pair<2> p2(prepared("rectangle(nx=8,ny=8)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=9,y0=-0.0875,y1=1.0375)"), "xmin");
  const auto [mean2, nodal2] = linear_field_changes(p2, PartnerStates::MeanGradient);
  INFO("2-D: mean gradient " << mean2 << ", nodal " << nodal2);
  CHECK(mean2 <= 1e-14);
  CHECK(nodal2 > 1e-4);
  Pair<3> p3(prepared("box(nx=4,ny=4,nz=4,type=mixed)"), "xmax",
             prepared("box(x0=1,x1=2,nx=2,ny=7,nz=6,y0=-0.1,y1=1.1,z0=-0.05,z1=1.05,type=tet)"),
             "xmin");
  const auto [mean3, nodal3] = linear_field_changes(p3, PartnerStates::MeanGradient);
  INFO("3-D: mean gradient " << mean3 << ", nodal " << nodal3);
  CHECK(mean3 <= 1e-14);
  CHECK(nodal3 > 1e-4);
  Pair<2> m2(prepared("rectangle(nx=6,ny=7,type=mixed)"), "xmax",
             prepared("rectangle(x0=1,x1=2,nx=3,ny=7,type=tri)"), "xmin");
  CHECK(carried_equals_nodal(m2, random_gradient(m2.ma, 13, 1.0), random_gradient(m2.mb, 14, 1.0),
                             PartnerStates::MeanGradient));
  Pair<3> m3(prepared("box(nx=3,ny=4,nz=5,type=prism)"), "xmax",
             prepared("box(x0=1,x1=2,nx=2,ny=4,nz=5,type=hex)"), "xmin");
  CHECK(carried_equals_nodal(m3, random_gradient(m3.ma, 13, 1.0), random_gradient(m3.mb, 14, 1.0),
                             PartnerStates::MeanGradient));
  // A straight, fully covered line with the same normal spacing on both sides (the vortex
  // cases' geometry): eq. (1) conserves sum W V there, and so does the mean-gradient exchange
  // (each pair's corrections cancel); one-sided carried states do not.
  Pair<2> c2(prepared("rectangle(nx=8,ny=8)"), "xmax", prepared("rectangle(x0=1,x1=2,nx=8,ny=9)"),
             "xmin");
  c2.update();
  const auto defect = [&](const PartnerStates* mode) {
    const auto wa = random_state(c2.ma, 21), wb = random_state(c2.mb, 22);
    PartnerGradients<2, Space> g;
    g.gradient_a = random_gradient(c2.ma, 23, 1.0);
    g.gradient_b = random_gradient(c2.mb, 24, 1.0);
    g.limiter_a = random_state(c2.ma, 25);
    g.limiter_b = random_state(c2.mb, 26);
    if (mode) g.mode = *mode;
    const InterfaceReport r = mode ? couple_interface(c2.iface, c2.ma, wa, c2.mb, wb, g)
                                   : couple_interface(c2.iface, c2.ma, wa, c2.mb, wb);
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(r.defect[k]) / std::abs(r.conserved_before[k]));
    }
    return worst;
  };
  const PartnerStates mean = PartnerStates::MeanGradient, carried = PartnerStates::Gradient;
  const double d_nodal = defect(nullptr), d_mean = defect(&mean), d_carried = defect(&carried);
  INFO("relative defects: nodal " << d_nodal << ", mean gradient " << d_mean << ", carried "
                                  << d_carried);
  CHECK(d_nodal <= 1e-14);
  CHECK(d_mean <= 1e-14);
  CHECK(d_carried > 1e-6);
}
