// Classical overlapping Chimera: donors and weights reproduce linear fields exactly for every
// element type (2-D and 3-D, jittered, moved and rotated donor grids, walk and bin search);
// hole cutting by a circle and a sphere (with and without offset); fringe layers against a
// brute-force construction; orphans counted and listed; every backend gives the same bits.
#include "chimera/overset_assembly.hpp"
#include "chimera_test_support.hpp"

#include <algorithm>
#include <cstring>
#include <random>
#include <set>

using namespace redyn::chimera;
using namespace redyn::chimera::test;
using redyn::mesh::PreparedZone;

namespace {

template <class View>
auto host(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

/// Zone 0 of a spec with interior nodes (off the bounding box) moved by up to `amplitude` of
/// the lattice spacing h, from a fixed seed.
PreparedZone jittered(const std::string& spec, double amplitude, double h) {
  redyn::mesh::Zone z = redyn::mesh::generate_mesh(spec).zones.at(0);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& x : z.coordinates) {
    const double c[3] = {x.x, x.y, x.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  std::mt19937 rng(11);
  const auto uniform = [&] { return 2.0 * (static_cast<double>(rng()) / 4294967295.0) - 1.0; };
  for (auto& x : z.coordinates) {
    const double dx = uniform() * amplitude * h, dy = uniform() * amplitude * h,
                 dz = uniform() * amplitude * h;
    const double c[3] = {x.x, x.y, x.z};
    bool inner = true;
    for (int k = 0; k < z.dimension; ++k) {
      inner = inner && c[k] > lo[k] + 1e-9 && c[k] < hi[k] - 1e-9;
    }
    if (!inner) {
      continue;
    }
    x.x += dx;
    x.y += dy;
    if (z.dimension == 3) {
      x.z += dz;
    }
  }
  return redyn::mesh::prepare_zone(std::move(z), spec + " jittered");
}

std::vector<std::string> patch_names(const PreparedZone& p) {
  std::vector<std::string> names;
  for (const auto& patch : p.zone.patches) {
    names.push_back(patch.name);
  }
  return names;
}

/// A linear field per primitive variable.
double linear(const double* x, int v) {
  constexpr double a[5] = {1.0, -0.5, 2.0, 0.25, 3.0};
  constexpr double b[5][3] = {
      {0.7, -1.3, 0.4}, {-0.2, 0.9, 1.1}, {1.5, 0.3, -0.6}, {-1.1, -0.4, 0.8}, {0.25, 1.7, -0.9}};
  return a[v] + b[v][0] * x[0] + b[v][1] * x[1] + b[v][2] * x[2];
}

template <int Dim, class ExecSpace>
Kokkos::View<double* [Dim + 2], typename ExecSpace::memory_space> sample_linear(
    const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m) {
  const auto x = host(m.coordinates);
  Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space> w("test::w", m.node_count);
  auto h = Kokkos::create_mirror_view(w);
  for (Index i = 0; i < m.node_count; ++i) {
    double y[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < Dim; ++k) {
      y[k] = x(i, k);
    }
    for (int v = 0; v < Dim + 2; ++v) {
      h(i, v) = linear(y, v);
    }
  }
  Kokkos::deep_copy(w, h);
  return w;
}

/// Worst interpolation error of a linear field at the receivers of grid 1 (donor grid 0).
template <int Dim, class ExecSpace>
double receiver_error(const OversetAssembly<Dim, ExecSpace>& a,
                      const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m0,
                      const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m1) {
  const auto q0 = sample_linear(m0);
  Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space> q1("q1", m1.node_count);
  interpolate_fringes(a, q0, q1);
  const auto h = host(q1);
  const auto x = host(m1.coordinates);
  const auto receivers = host(a.grids[1].receivers);
  double worst = 0.0;
  for (Index t = 0; t < a.grids[1].receiver_count; ++t) {
    const Index n = receivers(t);
    double y[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < Dim; ++k) {
      y[k] = x(n, k);
    }
    for (int v = 0; v < Dim + 2; ++v) {
      worst = std::max(worst, std::abs(h(n, v) - linear(y, v)));
    }
  }
  return worst;
}

/// Donor grid `donor_spec` (jittered, rotated about its centre and shifted) and a receiver
/// box/rectangle inside it whose every patch is an outer patch; two assemblies (the second
/// after another motion, so that donors are found by the walk).
template <int Dim>
void require_linear_exactness(const std::string& donor_spec, const std::string& receiver_spec,
                              double h) {
  const PreparedZone p0 = jittered(donor_spec, 0.2, h);
  const PreparedZone p1 = prepared(receiver_spec);
  auto m0 = device<Dim>(p0);
  auto m1 = device<Dim>(p1);
  const auto about_centre = [](double t, double shift) {
    return [=](double* x) {
      x[0] -= 0.5;
      x[1] -= 0.5;
      rotate_z(t, 0.5 + shift, 0.5 - shift, 0.5 * shift)(x);
    };
  };
  move_device_coordinates(m0, about_centre(0.3, 0.02));
  OversetGridSettings s0{"donor", {}, {}}, s1{"receiver", {}, patch_names(p1)};
  auto a = build_overset_assembly(p0.zone, m0, s0, p1.zone, m1, s1);
  INFO(donor_spec << " -> " << receiver_spec);
  for (int step = 0; step < 2; ++step) {
    const auto r = assemble_overset(a, m0, m1);
    INFO("step " << step);
    CHECK(r[0].receivers == 0);
    CHECK(r[1].receivers > 0);
    CHECK(r[1].receivers == r[1].outer_fringe);
    CHECK(r[1].orphans == 0);
    if (step == 0) {
      CHECK(r[1].bin_donors == r[1].receivers);
    }
    CHECK(r[1].walk_donors + r[1].bin_donors == r[1].receivers);
    if (step == 1) {
      CHECK(r[1].walk_donors >= 0.9 * r[1].receivers);
    }
    CHECK(receiver_error(a, m0, m1) <= 1e-12);
    // No wall on either grid: both statuses are fixed after the first assembly, and the
    // second one (walk donors, moved donor grid) reuses them.
    CHECK(a.status_fixed[0]);
    CHECK(a.status_fixed[1]);
    move_device_coordinates(m0, about_centre(0.01, 0.004));
  }
}

}  // namespace

TEST_CASE("device face table matches mesh::local_face", "[unit]") {
  for (int t = 1; t < redyn::mesh::element_type_count; ++t) {
    const auto type = static_cast<redyn::mesh::ElementType>(t);
    REQUIRE(element_face_count(t) == redyn::mesh::face_count(type));
    REQUIRE(element_node_count(t) == redyn::mesh::node_count(type));
    for (int f = 0; f < element_face_count(t); ++f) {
      int nodes[4];
      const int size = element_face(t, f, nodes);
      const auto& lf = redyn::mesh::local_face(type, f);
      REQUIRE(size == (redyn::mesh::element_dimension(type) == 2 ? 2 : lf.size));
      for (int k = 0; k < size; ++k) {
        CHECK(nodes[k] == lf.nodes[k]);
      }
    }
  }
}

TEST_CASE("classical donors reproduce linear fields exactly on every element type", "[unit]") {
  for (const char* type : {"tri", "quad", "mixed"}) {
    require_linear_exactness<2>(std::string("rectangle(nx=10,ny=10,type=") + type + ")",
                                "rectangle(x0=0.31,x1=0.69,y0=0.33,y1=0.71,nx=7,ny=6,type=tri)",
                                0.1);
  }
  for (const char* type : {"hex", "prism", "tet", "pyramid", "mixed"}) {
    require_linear_exactness<3>(std::string("box(nx=6,ny=6,nz=6,type=") + type + ")",
                                "box(x0=0.32,x1=0.68,y0=0.31,y1=0.69,z0=0.3,z1=0.7,nx=4,ny=4,"
                                "nz=5,type=mixed)",
                                1.0 / 6);
  }
}

namespace {

/// Checks the fringe layers of grid g against a brute-force construction from the edges, and
/// returns the status per node.
template <int Dim, class ExecSpace>
std::vector<int> require_fringe_layers(const OversetAssembly<Dim, ExecSpace>& a, int g,
                                       const PreparedZone& p) {
  const auto s = host(a.grids[g].status);
  const auto outer = host(a.grids[g].outer_flag);
  const Index n = a.grids[g].node_count;
  std::vector<std::vector<Index>> neighbours(n);
  for (const auto& e : p.metrics.edges) {
    neighbours[e[0]].push_back(e[1]);
    neighbours[e[1]].push_back(e[0]);
  }
  std::vector<int> expect(n);
  for (Index i = 0; i < n; ++i) {
    expect[i] = s(i) == hole_node ? hole_node : field_node;
  }
  const auto layer = [&](int seed, int mark) {
    std::vector<int> next = expect;
    for (Index i = 0; i < n; ++i) {
      if (expect[i] != field_node) {
        continue;
      }
      for (Index j : neighbours[i]) {
        if (expect[j] == seed) {
          next[i] = mark;
        }
      }
    }
    expect = next;
  };
  layer(hole_node, fringe_layer1);
  layer(fringe_layer1, fringe_layer2);
  for (Index i = 0; i < n; ++i) {
    if (expect[i] == field_node && outer(i)) {
      expect[i] = outer_layer1;
    }
  }
  layer(outer_layer1, outer_layer2);
  std::vector<int> got(n);
  for (Index i = 0; i < n; ++i) {
    got[i] = s(i);
  }
  CHECK(got == expect);
  // Receivers: every fringe node, ascending.
  const auto receivers = host(a.grids[g].receivers);
  std::vector<Index> listed(receivers.data(), receivers.data() + a.grids[g].receiver_count);
  std::vector<Index> fringe;
  for (Index i = 0; i < n; ++i) {
    if (got[i] >= fringe_layer1) {
      fringe.push_back(i);
    }
  }
  CHECK(listed == fringe);
  return got;
}

}  // namespace

TEST_CASE("hole cutting by a circle, fringe layers and donors of a body grid", "[unit]") {
  const PreparedZone background = prepared("rectangle(x0=-2,x1=2,y0=-2,y1=2,nx=40,ny=40)");
  const PreparedZone body = redyn::mesh::prepare_zone(annulus(0.5, 1.5, 64, 10), "annulus");
  auto m0 = device<2>(background);
  auto m1 = device<2>(body);
  for (const double offset : {0.0, 0.2}) {
    OversetSettings settings;
    settings.hole_offset = offset;
    auto a = build_overset_assembly(background.zone, m0, {"background", {}, {}}, body.zone, m1,
                                    {"body", {"inner"}, {"outer"}}, settings);
    const auto r = assemble_overset(a, m0, m1);
    INFO("offset " << offset);
    const std::vector<int> s = require_fringe_layers(a, 0, background);
    require_fringe_layers(a, 1, body);
    const auto x = host(m0.coordinates);
    const double radius = 0.5 + offset;
    Index holes = 0;
    for (Index i = 0; i < m0.node_count; ++i) {
      const double rr = std::hypot(x(i, 0), x(i, 1));
      if (rr < radius - 0.02) {
        CHECK(s[i] == hole_node);
      }
      if (rr > radius + 0.02) {
        CHECK(s[i] != hole_node);
      }
      holes += s[i] == hole_node;
    }
    CHECK(holes > 0);
    CHECK(r[0].hole_nodes == holes);
    // The hole list: every hole node, ascending.
    std::vector<Index> hole_list;
    for (Index i = 0; i < m0.node_count; ++i) {
      if (s[i] == hole_node) {
        hole_list.push_back(i);
      }
    }
    REQUIRE(a.grids[0].hole_count == holes);
    const auto listed = host(a.grids[0].holes);
    CHECK(std::vector<Index>(listed.data(), listed.data() + holes) == hole_list);
    CHECK(a.grids[1].hole_count == 0);
    CHECK(r[0].fringe_layer1 > 0);
    CHECK(r[0].fringe_layer2 > 0);
    CHECK(r[1].hole_nodes == 0);
    CHECK(r[1].outer_fringe == 2 * 64);
    CHECK(r[0].orphans == 0);
    CHECK(r[1].orphans == 0);
    CHECK(r[0].receivers == r[0].fringe_layer1 + r[0].fringe_layer2);
    // The body's wall cuts the background, whose status must follow every motion; nothing
    // cuts the body grid (the background has no wall).
    CHECK(!a.status_fixed[0]);
    CHECK(a.status_fixed[1]);
  }
}

TEST_CASE("hole cutting by a sphere", "[unit]") {
  // The wall: a cube's surface mapped onto the sphere of radius 0.8 (a closed polyhedron).
  redyn::mesh::Zone ball =
      redyn::mesh::generate_mesh("box(x0=-1,x1=1,y0=-1,y1=1,z0=-1,z1=1,nx=6,ny=6,nz=6,type=tet)")
          .zones.at(0);
  for (auto& x : ball.coordinates) {
    const double r = std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z);
    const double inf = std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    if (r > 0.0) {
      x = x * (0.8 * inf / r);
    }
  }
  const PreparedZone body = redyn::mesh::prepare_zone(std::move(ball), "ball");
  const PreparedZone background =
      prepared("box(x0=-2,x1=2,y0=-2,y1=2,z0=-2,z1=2,nx=16,ny=16,nz=16)");
  auto m0 = device<3>(background);
  auto m1 = device<3>(body);
  auto a = build_overset_assembly(background.zone, m0, {"background", {}, {}}, body.zone, m1,
                                  {"ball", patch_names(body), {}});
  const auto r = assemble_overset(a, m0, m1);
  const std::vector<int> s = require_fringe_layers(a, 0, background);
  const auto x = host(m0.coordinates);
  for (Index i = 0; i < m0.node_count; ++i) {
    const double rr = std::sqrt(x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1) + x(i, 2) * x(i, 2));
    if (rr < 0.7) {
      CHECK(s[i] == hole_node);
    }
    if (rr > 0.82) {
      CHECK(s[i] != hole_node);
    }
  }
  CHECK(r[0].hole_nodes > 0);
  CHECK(r[0].fringe_layer1 > 0);
}

TEST_CASE("receivers outside the donor grid are orphans, counted and listed", "[unit]") {
  const PreparedZone donor = prepared("rectangle(nx=10,ny=10,type=mixed)");
  const PreparedZone receiver = prepared("rectangle(x0=0.55,x1=1.55,y0=0.25,y1=1.25,nx=10,ny=10)");
  auto m0 = device<2>(donor);
  auto m1 = device<2>(receiver);
  auto a = build_overset_assembly(donor.zone, m0, {"donor", {}, {}}, receiver.zone, m1,
                                  {"receiver", {}, patch_names(receiver)});
  const auto r = assemble_overset(a, m0, m1);
  const auto x = host(m1.coordinates);
  const auto receivers = host(a.grids[1].receivers);
  std::vector<Index> expect;
  for (Index t = 0; t < a.grids[1].receiver_count; ++t) {
    const Index n = receivers(t);
    if (x(n, 0) > 1.0 || x(n, 1) > 1.0) {
      expect.push_back(n);
    }
  }
  CHECK(r[1].orphans == static_cast<Index>(expect.size()));
  CHECK(r[1].orphans > 0);
  expect.resize(std::min<std::size_t>(expect.size(), 100));
  CHECK(r[1].orphan_nodes == expect);
  CHECK(receiver_error(a, m0, m1) > 0.0);  // orphans keep their (zero) values
}

namespace {

/// A flow state of positive density and pressure from the linear fields, as conservative
/// variables: (primitive (rho, u.., p) at node i) -> U.
template <int Dim, class ExecSpace>
Kokkos::View<double* [Dim + 2], typename ExecSpace::memory_space> sample_state(
    const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m, double shift) {
  auto w = host(sample_linear(m));
  const redyn::kernels::IdealGas gas;
  for (Index i = 0; i < m.node_count; ++i) {
    redyn::kernels::Primitive<Dim> q;
    q.rho = 8.0 + shift + w(i, 0);
    for (int k = 0; k < Dim; ++k) {
      q.u[k] = w(i, 1 + k);
    }
    q.p = 9.0 - shift + w(i, Dim + 1);
    redyn::kernels::store(w, i, redyn::kernels::to_conservative(q, gas));
  }
  Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space> u("test::u", m.node_count);
  Kokkos::deep_copy(u, w);
  return u;
}

/// couple_overset() on the current assembly against its definition: every node's primitives
/// refreshed, interpolate_fringes(), the receivers' states from their primitives and the holes
/// back to the step's start. Returns how many values differ in their bits (states of every
/// node, primitives of the receivers).
template <int Dim, class ExecSpace>
std::size_t overset_coupling_differences(const OversetAssembly<Dim, ExecSpace>& a,
                                         const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m0,
                                         const redyn::mesh::DeviceMesh<Dim, ExecSpace>& m1) {
  using StateView = Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space>;
  const redyn::kernels::IdealGas gas;
  const redyn::mesh::DeviceMesh<Dim, ExecSpace>* meshes[2] = {&m0, &m1};
  OversetFlowState<StateView> s[2];
  StateView reference_u[2], reference_prim[2];
  for (int g = 0; g < 2; ++g) {
    const Index n = meshes[g]->node_count;
    s[g].conservative = sample_state(*meshes[g], 0.0);
    s[g].stage_start = sample_state(*meshes[g], 0.5);
    s[g].primitive = StateView("test::stale_primitive", n);
    Kokkos::deep_copy(s[g].primitive, 1e3);  // stale: the coupling must not read it
    auto u = host(s[g].conservative);
    auto q = Kokkos::create_mirror(Kokkos::HostSpace(), u);  // a copy, not u itself
    for (Index i = 0; i < n; ++i) {
      redyn::kernels::store(
          q, i, redyn::kernels::to_primitive(redyn::kernels::load_conservative<Dim>(u, i), gas));
    }
    reference_prim[g] = StateView("test::primitive", n);
    Kokkos::deep_copy(reference_prim[g], q);
  }
  interpolate_fringes(a, reference_prim[0], reference_prim[1]);
  for (int g = 0; g < 2; ++g) {
    // A copy (host() of a host View is the View itself).
    auto u = Kokkos::create_mirror(Kokkos::HostSpace(), s[g].conservative);
    Kokkos::deep_copy(u, s[g].conservative);
    const auto u0 = host(s[g].stage_start);
    const auto q = host(reference_prim[g]);
    const auto receivers = host(a.grids[g].receivers);
    for (Index t = 0; t < a.grids[g].receiver_count; ++t) {
      redyn::kernels::store(u, receivers(t),
                            redyn::kernels::to_conservative(
                                redyn::kernels::load_primitive<Dim>(q, receivers(t)), gas));
    }
    const auto status = host(a.grids[g].status);
    for (Index i = 0; i < meshes[g]->node_count; ++i) {
      if (status(i) == hole_node) {
        for (int v = 0; v < Dim + 2; ++v) {
          u(i, v) = u0(i, v);
        }
      }
    }
    reference_u[g] = StateView("test::reference_u", meshes[g]->node_count);
    Kokkos::deep_copy(reference_u[g], u);
  }
  couple_overset(a, s[0], s[1], gas);
  std::size_t differences = 0;
  const auto differ = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) != 0; };
  for (int g = 0; g < 2; ++g) {
    const auto u = host(s[g].conservative), r = host(reference_u[g]);
    for (std::size_t k = 0; k < u.size(); ++k) {
      differences += differ(u.data()[k], r.data()[k]);
    }
    const auto q = host(s[g].primitive), qr = host(reference_prim[g]);
    const auto receivers = host(a.grids[g].receivers);
    for (Index t = 0; t < a.grids[g].receiver_count; ++t) {
      for (int v = 0; v < Dim + 2; ++v) {
        differences += differ(q(receivers(t), v), qr(receivers(t), v));
      }
    }
  }
  return differences;
}

}  // namespace

TEST_CASE("the overset coupling gives the bits of refreshed primitives, interpolation and states",
          "[unit]") {
  SECTION("a circle body grid cutting a hole, before and after a rotation") {
    const PreparedZone background =
        prepared("rectangle(x0=-2,x1=2,y0=-2,y1=2,nx=30,ny=30,type=mixed)");
    const PreparedZone body = redyn::mesh::prepare_zone(annulus(0.5, 1.5, 48, 8), "annulus");
    auto m0 = device<2>(background);
    auto m1 = device<2>(body);
    OversetSettings settings;
    settings.hole_offset = 0.1;
    auto a = build_overset_assembly(background.zone, m0, {"background", {}, {}}, body.zone, m1,
                                    {"body", {"inner"}, {"outer"}}, settings);
    for (int step = 0; step < 2; ++step) {
      const auto r = assemble_overset(a, m0, m1);
      REQUIRE(r[0].hole_nodes > 0);
      REQUIRE(r[0].receivers > 0);
      REQUIRE(r[1].receivers > 0);
      CHECK(overset_coupling_differences(a, m0, m1) == 0);
      move_device_coordinates(m1, rotate_z(0.05, 0.02, -0.01));
    }
  }
  SECTION("two grids overlapping by two cells: donor elements hold the other grid's receivers") {
    const PreparedZone left = prepared("rectangle(x0=0,x1=1.1,y0=0,y1=1,nx=11,ny=10,type=mixed)");
    const PreparedZone right = prepared("rectangle(x0=0.9,x1=2,y0=0,y1=1,nx=11,ny=11)");
    auto m0 = device<2>(left);
    auto m1 = device<2>(right);
    auto a = build_overset_assembly(left.zone, m0, {"left", {}, {"xmax"}}, right.zone, m1,
                                    {"right", {}, {"xmin"}});
    const auto r = assemble_overset(a, m0, m1);
    REQUIRE(r[0].receivers > 0);
    REQUIRE(r[1].receivers > 0);
    CHECK(overset_coupling_differences(a, m0, m1) == 0);
  }
  SECTION("receivers with orphans, in 3-D") {
    const PreparedZone donor = prepared("box(nx=5,ny=5,nz=5,type=mixed)");
    const PreparedZone receiver =
        prepared("box(x0=0.55,x1=1.55,y0=0.25,y1=1.25,z0=0.1,z1=1.1,nx=5,ny=5,nz=5,type=mixed)");
    auto m0 = device<3>(donor);
    auto m1 = device<3>(receiver);
    auto a = build_overset_assembly(donor.zone, m0, {"donor", {}, {}}, receiver.zone, m1,
                                    {"receiver", {}, patch_names(receiver)});
    const auto r = assemble_overset(a, m0, m1);
    REQUIRE(r[1].orphans > 0);
    REQUIRE(r[1].receivers > r[1].orphans);
    CHECK(overset_coupling_differences(a, m0, m1) == 0);
  }
}

namespace {

/// Status, receivers, donor weights and interpolated primitives of a circle body grid in a
/// background (hole cut with offset, fringes, walk after a rotation) on one backend.
template <class ExecSpace>
std::vector<double> circle_assembly_bits(const PreparedZone& background, const PreparedZone& body) {
  auto m0 = device<2, ExecSpace>(background);
  auto m1 = device<2, ExecSpace>(body);
  OversetSettings settings;
  settings.hole_offset = 0.1;
  auto a = build_overset_assembly(background.zone, m0, {"background", {}, {}}, body.zone, m1,
                                  {"body", {"inner"}, {"outer"}}, settings);
  std::vector<double> out;
  for (int step = 0; step < 2; ++step) {
    assemble_overset(a, m0, m1);
    Kokkos::View<double*[4], typename ExecSpace::memory_space> q0("q0", m0.node_count),
        q1("q1", m1.node_count);
    Kokkos::deep_copy(q0, host(sample_linear(m0)));
    Kokkos::deep_copy(q1, host(sample_linear(m1)));
    interpolate_fringes(a, q0, q1);
    for (const auto& view : {q0, q1}) {
      const auto h = host(view);
      out.insert(out.end(), h.data(), h.data() + h.size());
    }
    for (int g = 0; g < 2; ++g) {
      const auto w = host(a.grids[g].donor_weights);
      out.insert(out.end(), w.data(), w.data() + w.size());
      const auto s = host(a.grids[g].status);
      for (std::size_t i = 0; i < s.size(); ++i) {
        out.push_back(s(i));
      }
    }
    move_device_coordinates(m1, rotate_z(0.05, 0.02, -0.01));
  }
  return out;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("2-D hole cut, fringes and donors are bitwise identical on every backend",
                        "[unit]", redyn::EnabledExecutionSpaces) {
  using Reference = std::tuple_element_t<0, redyn::EnabledExecutionSpaces>;
  const PreparedZone background =
      prepared("rectangle(x0=-2,x1=2,y0=-2,y1=2,nx=30,ny=30,type=mixed)");
  const PreparedZone body = redyn::mesh::prepare_zone(annulus(0.5, 1.5, 48, 8), "annulus");
  const std::vector<double> r = circle_assembly_bits<Reference>(background, body);
  const std::vector<double> t = circle_assembly_bits<TestType>(background, body);
  REQUIRE(r.size() == t.size());
  CHECK(std::memcmp(r.data(), t.data(), r.size() * sizeof(double)) == 0);
}

TEMPLATE_LIST_TEST_CASE("assembly and interpolation are bitwise identical on every backend",
                        "[unit]", redyn::EnabledExecutionSpaces) {
  using Reference = std::tuple_element_t<0, redyn::EnabledExecutionSpaces>;
  const PreparedZone background =
      jittered("box(x0=-2,x1=2,y0=-2,y1=2,z0=-2,z1=2,nx=10,ny=10,nz=10,type=mixed)", 0.2, 0.4);
  const PreparedZone body =
      prepared("box(x0=-1,x1=1,y0=-1,y1=1,z0=-1,z1=1,nx=6,ny=6,nz=6,type=mixed)");
  const auto bits = [&](auto space) {
    using ExecSpace = decltype(space);
    auto m0 = device<3, ExecSpace>(background);
    auto m1 = device<3, ExecSpace>(body);
    move_device_coordinates(m1, rotate_z(0.2, 0.05, -0.03, 0.02));
    // A moving inner box receiving on its outer boundary from a jittered mixed background.
    auto a = build_overset_assembly(background.zone, m0, {"background", {}, {}}, body.zone, m1,
                                    {"body", {}, patch_names(body)});
    std::vector<double> out;
    for (int step = 0; step < 2; ++step) {
      assemble_overset(a, m0, m1);
      const auto q0 = sample_linear(m0);
      Kokkos::View<double* [5], typename ExecSpace::memory_space> q1("q1", m1.node_count);
      interpolate_fringes(a, q0, q1);
      const auto h = host(q1);
      out.insert(out.end(), h.data(), h.data() + h.size());
      const auto w = host(a.grids[1].donor_weights);
      out.insert(out.end(), w.data(), w.data() + w.size());
      const auto s = host(a.grids[0].status);
      for (std::size_t i = 0; i < s.size(); ++i) {
        out.push_back(s(i));
      }
      move_device_coordinates(m1, rotate_z(0.02, 0.01));
    }
    return out;
  };
  const std::vector<double> r = bits(Reference());
  const std::vector<double> t = bits(TestType());
  REQUIRE(r.size() == t.size());
  CHECK(std::memcmp(r.data(), t.data(), r.size() * sizeof(double)) == 0);
}
