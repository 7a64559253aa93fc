// Slope limiters and MUSCL reconstruction: Barth-Jespersen leaves linear fields unlimited and
// keeps the midpoint states of a step within the neighbourhood bounds; Venkatakrishnan tends to
// 1 for smooth fields as K grows; phi stays in [0, 1]; linear fields are reconstructed exactly;
// the positivity fallback returns edges to first order and is counted; the van Albada edge
// limiter is a smooth convex average, exact for linear fields and far below the unlimited
// overshoot at a step; every backend gives the same bits, and so does the fused gradient +
// limiter pass.
#include "kernels/execution_spaces.hpp"
#include "kernels/gradients.hpp"
#include "kernels/limiters.hpp"
#include "kernels/reconstruction.hpp"
#include "test_gradients_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace redyn::kernels;
using namespace redyn::kernels::test;
using redyn::mesh::Index;

namespace {

template <int Dim, class ExecSpace = Space>
using DeviceMesh = redyn::mesh::DeviceMesh<Dim, ExecSpace>;

/// Device gradients (corrected Green-Gauss unless told) of `w`.
template <int Dim, class ExecSpace>
GradientField<Dim, ExecSpace> gradients_of(
    const DeviceMesh<Dim, ExecSpace>& m, const PrimitiveView<Dim, ExecSpace>& w,
    GradientMethod method = GradientMethod::CorrectedGreenGauss) {
  GradientField<Dim, ExecSpace> grad("test::gradients", m.node_count);
  compute_gradients(make_gradient_operator(m, method), m, w, grad);
  return grad;
}

/// Device limiter values of `w` with gradients `grad`.
template <int Dim, class ExecSpace>
LimiterField<Dim, ExecSpace> limiter_of(const DeviceMesh<Dim, ExecSpace>& m, LimiterType type,
                                        const PrimitiveView<Dim, ExecSpace>& w,
                                        const GradientField<Dim, ExecSpace>& grad,
                                        const LimiterOptions& options = {}) {
  LimiterField<Dim, ExecSpace> phi("test::limiter", m.node_count);
  compute_limiters(make_limiter(m, type, options), m, w, grad, phi);
  return phi;
}

/// Min and max of W over node i and its edge neighbours (the limiter's bounds), on the host.
template <int Dim, class HostMesh, class HostW>
std::pair<double, double> bounds(const HostMesh& h, const HostW& w, Index i, int v) {
  double lo = w(i, v), hi = w(i, v);
  for (Index q = h.offsets(i); q < h.offsets(i + 1); ++q) {
    const Index e = h.edges(q);
    const Index j = h.edge_nodes(e, 0) == i ? h.edge_nodes(e, 1) : h.edge_nodes(e, 0);
    lo = std::min(lo, w(j, v));
    hi = std::max(hi, w(j, v));
  }
  return {lo, hi};
}

/// Host copies of the mesh arrays the checks walk.
template <int Dim>
struct HostMesh {
  explicit HostMesh(const DeviceMesh<Dim>& m)
      : node_count(m.node_count),
        edge_count(m.edge_count),
        offsets(to_host(m.node_edge_offsets)),
        edges(to_host(m.node_edges)),
        edge_nodes(to_host(m.edge_nodes)),
        x(to_host(m.coordinates)) {}
  Index node_count, edge_count;
  Kokkos::View<Index*, Kokkos::HostSpace> offsets, edges;
  Kokkos::View<Index* [2], Kokkos::HostSpace> edge_nodes;
  Kokkos::View<double* [Dim], Kokkos::HostSpace> x;
};

/// MUSCL states of every edge from the device functor, and its fallback count.
template <int Dim, class ExecSpace>
struct EdgeStateResult {
  Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space> left, right;
  Kokkos::View<int*, typename ExecSpace::memory_space> flags;
  Index first_order_edges = 0;
};

template <int Dim, class ExecSpace>
EdgeStateResult<Dim, ExecSpace> edge_states(const DeviceMesh<Dim, ExecSpace>& m,
                                            ReconstructionOrder order,
                                            const PrimitiveView<Dim, ExecSpace>& w,
                                            const GradientField<Dim, ExecSpace>& grad,
                                            const LimiterField<Dim, ExecSpace>& phi,
                                            const Limiter<Dim, ExecSpace>* edge_limiter = nullptr) {
  EdgeStateResult<Dim, ExecSpace> r;
  r.left = decltype(r.left)("test::left", m.edge_count);
  r.right = decltype(r.right)("test::right", m.edge_count);
  r.flags = decltype(r.flags)("test::first_order_edges", m.edge_count);
  const MusclEdgeStates<Dim, ExecSpace> states = make_muscl_edge_states(
      m, order, grad, phi, r.flags,
      edge_limiter
          ? Kokkos::View<const double*, typename ExecSpace::memory_space>(edge_limiter->epsilon2)
          : Kokkos::View<const double*, typename ExecSpace::memory_space>());
  const auto edge_nodes = m.edge_nodes;
  const auto left = r.left;
  const auto right = r.right;
  Kokkos::parallel_for(
      REDYN_LABEL("test::muscl_edge_states"), Kokkos::RangePolicy<ExecSpace>(0, m.edge_count),
      KOKKOS_LAMBDA(const Index e) {
        Primitive<Dim> wl, wr;
        states.template operator()<Dim>(w, e, edge_nodes(e, 0), edge_nodes(e, 1), wl, wr);
        for (int v = 0; v < Dim + 2; ++v) {
          left(e, v) = primitive_component(wl, v);
          right(e, v) = primitive_component(wr, v);
        }
      });
  r.first_order_edges = count_first_order_edges<ExecSpace>(r.flags, m.edge_count);
  return r;
}

template <class HostPhi>
void require_unit_interval(const HostPhi& phi) {
  for (std::size_t i = 0; i < phi.extent(0); ++i) {
    for (std::size_t v = 0; v < phi.extent(1); ++v) {
      INFO("node " << i << " variable " << v);
      REQUIRE(phi(i, v) >= 0.0);
      REQUIRE(phi(i, v) <= 1.0);
    }
  }
}

/// A linear field whose variable 0 varies along x only, so that edges along y (and z) join
/// nodes of equal value, next to the generic LinearField for the others.
template <int Dim>
struct PartlyAlignedLinearField {
  double operator()(const std::array<double, Dim>& x, int v) const {
    return v == 0 ? 1.0 + 0.8 * x[0] : LinearField<Dim>()(x, v);
  }
};

/// A step per variable across a tilted plane, values of very different magnitude.
template <int Dim>
struct StepField {
  double operator()(const std::array<double, Dim>& x, int v) const {
    double s = 0.37 + 0.05 * v;
    for (int k = 0; k < Dim; ++k) s -= (k == 0 ? 1.0 : 0.3 + 0.1 * v) * x[k] / Dim;
    const double low = 0.125 + v, high = 1.0 + 3.0 * v;
    return s > 0.0 ? high : low;
  }
};

/// 2 + sin(k . x + phase) per variable.
template <int Dim>
struct SineField {
  double operator()(const std::array<double, Dim>& x, int v) const {
    double arg = 0.3 * v;
    for (int k = 0; k < Dim; ++k) arg += (0.6 + 0.3 * k + 0.1 * v) * x[k];
    return 2.0 + std::sin(arg);
  }
};

/// Barth-Jespersen on a linear field: returns the number of node variables at which the
/// textbook form (no round-off guard) limits.
template <int Dim>
Index require_linear_fields_unlimited(const std::string& source, double jitter) {
  const auto m = device_mesh<Dim>(prepared_mesh(source, jitter));
  const HostMesh<Dim> h(m);
  const auto w = sample(m, PartlyAlignedLinearField<Dim>());
  const auto grad = gradients_of(m, w);
  const auto wh = to_host(w);
  // With the default round-off guard, phi = 1 at every node: exactly what exact arithmetic
  // gives for a linear field, whose increments (f_j - f_i)/2 are half the bound on their side.
  const auto guarded = to_host(limiter_of(m, LimiterType::BarthJespersen, w, grad));
  require_unit_interval(guarded);
  Index guarded_limited = 0;
  for (Index i = 0; i < h.node_count; ++i) {
    for (int v = 0; v < Dim + 2; ++v) guarded_limited += guarded(i, v) != 1.0;
  }
  INFO(source << " jitter " << jitter);
  CHECK(guarded_limited == 0);
  // Without it, phi = 1 still holds exactly unless node i is itself the extremum of its
  // neighbourhood and one of its neighbours has (numerically) the same value: then Delta_ij is
  // round-off whose sign is arbitrary, the bound on that side is 0, and phi_ij can be anything.
  LimiterOptions textbook;
  textbook.barth_jespersen_roundoff = 0.0;
  const auto phi = to_host(limiter_of(m, LimiterType::BarthJespersen, w, grad, textbook));
  require_unit_interval(phi);
  Index exposed = 0, exposed_limited = 0, violations = 0, first_violation = -1;
  for (Index i = 0; i < h.node_count; ++i) {
    for (int v = 0; v < Dim + 2; ++v) {
      double largest = 0.0;
      for (Index q = h.offsets(i); q < h.offsets(i + 1); ++q) {
        const Index e = h.edges(q);
        const Index j = h.edge_nodes(e, 0) == i ? h.edge_nodes(e, 1) : h.edge_nodes(e, 0);
        largest = std::max(largest, std::abs(wh(j, v) - wh(i, v)));
      }
      const double margin = 1e-8 * largest;
      bool level_neighbour = false;
      for (Index q = h.offsets(i); q < h.offsets(i + 1); ++q) {
        const Index e = h.edges(q);
        const Index j = h.edge_nodes(e, 0) == i ? h.edge_nodes(e, 1) : h.edge_nodes(e, 0);
        level_neighbour = level_neighbour || std::abs(wh(j, v) - wh(i, v)) <= margin;
      }
      const auto [lo, hi] = bounds<Dim>(h, wh, i, v);
      const bool extremum = hi - wh(i, v) <= margin || wh(i, v) - lo <= margin;
      if (extremum && level_neighbour) {
        ++exposed;
        exposed_limited += phi(i, v) < 1.0;
      } else if (phi(i, v) != 1.0) {
        if (violations++ == 0) first_violation = i;
      }
    }
  }
  INFO("textbook form: first node with phi < 1 " << first_violation << ", " << exposed
                                                 << " exposed node variables, " << exposed_limited
                                                 << " of them limited");
  CHECK(violations == 0);
  // On the lattices the aligned variable has such nodes, so the exception above is needed.
  if (jitter == 0.0 && source.rfind("naca", 0) != 0) CHECK(exposed > 0);
  return exposed_limited;
}

}  // namespace

TEST_CASE("Barth-Jespersen leaves linear fields unlimited", "[unit]") {
  Index textbook_limited = 0;
  for (const char* spec : {"rectangle(nx=7,ny=5,type=quad)", "rectangle(nx=7,ny=5,type=tri)",
                           "rectangle(nx=7,ny=5,type=mixed)"}) {
    textbook_limited += require_linear_fields_unlimited<2>(spec, 0.0);
    textbook_limited += require_linear_fields_unlimited<2>(spec, 0.3);
  }
  textbook_limited += require_linear_fields_unlimited<2>("naca(digits=0012,level=coarse)", 0.0);
  for (const char* spec : {"box(nx=4,ny=3,nz=5,type=hex)", "box(nx=4,ny=3,nz=6,type=mixed)"}) {
    textbook_limited += require_linear_fields_unlimited<3>(spec, 0.0);
    textbook_limited += require_linear_fields_unlimited<3>(spec, 0.12);
  }
  // The textbook form does limit some of the exposed nodes: the guard is needed.
  CHECK(textbook_limited > 0);
}

namespace {

template <int Dim>
void require_monotone_step(const std::string& source, double jitter, GradientMethod method) {
  const auto m = device_mesh<Dim>(prepared_mesh(source, jitter));
  const HostMesh<Dim> h(m);
  const auto w = sample(m, StepField<Dim>());
  const auto grad = gradients_of(m, w, method);
  const auto phi_device = limiter_of(m, LimiterType::BarthJespersen, w, grad);
  const auto phi = to_host(phi_device);
  require_unit_interval(phi);
  const auto wh = to_host(w);
  const auto gh = to_host(grad);
  const auto limited = edge_states(m, ReconstructionOrder::Second, w, grad, phi_device);
  LimiterField<Dim, Space> ones("test::ones", m.node_count);
  Kokkos::deep_copy(ones, 1.0);
  const auto unlimited = edge_states(m, ReconstructionOrder::Second, w, grad, ones);
  const auto left = to_host(limited.left), right = to_host(limited.right);
  const auto free_left = to_host(unlimited.left), free_right = to_host(unlimited.right);
  Index overshoots = 0, limited_nodes = 0;
  for (Index e = 0; e < h.edge_count; ++e) {
    const Index i = h.edge_nodes(e, 0), j = h.edge_nodes(e, 1);
    for (int v = 0; v < Dim + 2; ++v) {
      const auto [lo_i, hi_i] = bounds<Dim>(h, wh, i, v);
      const auto [lo_j, hi_j] = bounds<Dim>(h, wh, j, v);
      // Round-off, plus the guard: increments below 1e-10 of the range are not limited.
      const double tolerance = 1e-14 * (std::abs(lo_i) + std::abs(hi_i) + std::abs(hi_j)) +
                               1e-10 * std::max(hi_i - lo_i, hi_j - lo_j);
      INFO(source << " " << to_string(method) << ": edge " << e << " variable " << v);
      REQUIRE(left(e, v) >= lo_i - tolerance);
      REQUIRE(left(e, v) <= hi_i + tolerance);
      REQUIRE(right(e, v) >= lo_j - tolerance);
      REQUIRE(right(e, v) <= hi_j + tolerance);
      overshoots += free_left(e, v) > hi_i + tolerance || free_left(e, v) < lo_i - tolerance;
      overshoots += free_right(e, v) > hi_j + tolerance || free_right(e, v) < lo_j - tolerance;
    }
  }
  for (Index i = 0; i < h.node_count; ++i) {
    for (int v = 0; v < Dim + 2; ++v) {
      bool flat = true;
      for (int k = 0; k < Dim; ++k) flat = flat && gh(i, v, k) == 0.0;
      if (flat) REQUIRE(phi(i, v) == 1.0);  // away from the step nothing is limited
      limited_nodes += phi(i, v) < 1.0;
    }
  }
  CHECK(limited.first_order_edges == 0);
  // The unlimited states do overshoot, so the bounds above are a real test.
  CHECK(overshoots > 0);
  CHECK(limited_nodes > 0);
}

}  // namespace

TEST_CASE("Barth-Jespersen midpoint states of a step stay within the neighbourhood bounds",
          "[unit]") {
  for (GradientMethod method :
       {GradientMethod::CorrectedGreenGauss, GradientMethod::WeightedLeastSquares}) {
    require_monotone_step<2>("rectangle(nx=12,ny=9,type=mixed)", 0.3, method);
    require_monotone_step<2>("rectangle(nx=12,ny=9,type=tri)", 0.0, method);
    require_monotone_step<3>("box(nx=5,ny=4,nz=6,type=mixed)", 0.12, method);
    require_monotone_step<3>("box(nx=5,ny=4,nz=5,type=tet)", 0.0, method);
  }
}

namespace {

template <int Dim>
void require_venkatakrishnan_tends_to_one(const std::string& source, double jitter) {
  const auto m = device_mesh<Dim>(prepared_mesh(source, jitter));
  const auto w = sample(m, SineField<Dim>());
  const auto grad = gradients_of(m, w);
  Kokkos::View<double * [Dim + 2], Kokkos::HostSpace> previous;
  double previous_min = 0.0;
  for (double k : {0.3, 3.0, 30.0, 300.0}) {
    LimiterOptions options;
    options.venkatakrishnan_k = k;
    const auto phi = to_host(limiter_of(m, LimiterType::Venkatakrishnan, w, grad, options));
    require_unit_interval(phi);
    double lowest = 1.0;
    for (std::size_t i = 0; i < phi.extent(0); ++i) {
      for (int v = 0; v < Dim + 2; ++v) {
        lowest = std::min(lowest, phi(i, v));
        // eps^2 grows with K and phi_ij = (a + eps^2) / (b + eps^2) with a <= b grows with
        // eps^2: node by node, phi does not decrease (up to round-off).
        if (previous.extent(0) > 0) REQUIRE(phi(i, v) >= previous(i, v) - 1e-15);
      }
    }
    INFO(source << ": K = " << k << ", min phi " << lowest);
    if (k == 0.3) CHECK(lowest < 0.9);  // small K does limit the smooth field
    CHECK(lowest >= previous_min);
    previous = phi;
    previous_min = lowest;
  }
  CHECK(previous_min > 0.999);
}

}  // namespace

TEST_CASE("Venkatakrishnan tends to 1 for smooth fields as K grows", "[unit]") {
  require_venkatakrishnan_tends_to_one<2>("rectangle(nx=16,ny=16,type=mixed)", 0.3);
  require_venkatakrishnan_tends_to_one<3>("box(nx=6,ny=6,nz=6,type=mixed)", 0.12);
}

TEST_CASE("Venkatakrishnan-Wang is invariant under a rescaling of the variables", "[unit]") {
  // The cell-size form's eps^2 = (K dx)^3 has fixed units, so scaling a field by 300 (a Mach 20
  // post-shock pressure in units of the free stream's) limits its smooth variations more; with
  // eps = eps' (W_max - W_min) the limiter sees only the field's shape (Wang 1996).
  const auto m = device_mesh<2>(prepared_mesh("rectangle(nx=16,ny=16,type=mixed)", 0.3));
  const auto shaped = [](double scale) {
    return [scale](const std::array<double, 2>& x, int v) {
      return scale * (2.0 + std::sin(6.0 * x[0] + 4.0 * x[1] + v));
    };
  };
  const auto w1 = sample(m, shaped(1.0));
  const auto w300 = sample(m, shaped(300.0));
  const auto g1 = gradients_of(m, w1);
  const auto g300 = gradients_of(m, w300);
  LimiterOptions options;
  options.wang_epsilon = 0.05;
  const auto wang1 = to_host(limiter_of(m, LimiterType::VenkatakrishnanWang, w1, g1, options));
  const auto wang300 =
      to_host(limiter_of(m, LimiterType::VenkatakrishnanWang, w300, g300, options));
  const auto cell1 = to_host(limiter_of(m, LimiterType::Venkatakrishnan, w1, g1));
  const auto cell300 = to_host(limiter_of(m, LimiterType::Venkatakrishnan, w300, g300));
  require_unit_interval(wang1);
  require_unit_interval(wang300);
  double wang_change = 0.0, cell_change = 0.0, wang_min = 1.0;
  for (std::size_t i = 0; i < wang1.extent(0); ++i) {
    for (int v = 0; v < 4; ++v) {
      wang_change = std::max(wang_change, std::abs(wang300(i, v) - wang1(i, v)));
      cell_change = std::max(cell_change, std::abs(cell300(i, v) - cell1(i, v)));
      wang_min = std::min(wang_min, wang1(i, v));
    }
  }
  INFO("largest change of phi: Wang " << wang_change << ", cell size " << cell_change);
  CHECK(wang_change < 1e-12);
  CHECK(cell_change > 0.1);
  CHECK(wang_min < 1.0);  // the smooth extrema are still limited somewhere at eps' = 0.05
  LimiterOptions bad;
  bad.wang_epsilon = 0.0;
  CHECK_THROWS_AS(make_limiter(m, LimiterType::VenkatakrishnanWang, bad), std::invalid_argument);
  CHECK_NOTHROW(make_limiter(m, LimiterType::Venkatakrishnan, bad));
}

TEST_CASE("limiter values lie in [0, 1] for every limiter and field", "[unit]") {
  const auto m = device_mesh<2>(prepared_mesh("rectangle(nx=10,ny=10,type=mixed)", 0.3));
  // Uniform noise: no structure, every node a potential extremum.
  const auto noise = [](const std::array<double, 2>& x, int v) {
    return 1.0 + 0.5 * std::sin(1e3 * x[0] + 7e2 * x[1] + v);
  };
  const std::vector<PrimitiveView<2>> fields = {sample(m, noise), sample(m, StepField<2>()),
                                                sample(m, SineField<2>())};
  for (const auto& w : fields) {
    for (GradientMethod method :
         {GradientMethod::CorrectedGreenGauss, GradientMethod::PlainGreenGauss,
          GradientMethod::WeightedLeastSquares}) {
      const auto grad = gradients_of(m, w, method);
      for (LimiterType type : {LimiterType::None, LimiterType::BarthJespersen,
                               LimiterType::Venkatakrishnan, LimiterType::VenkatakrishnanWang}) {
        for (double k : {0.01, 5.0}) {
          INFO(to_string(method) << " " << to_string(type) << " K = " << k);
          LimiterOptions options;
          options.venkatakrishnan_k = k;
          options.wang_epsilon = k;
          const auto phi = to_host(limiter_of(m, type, w, grad, options));
          require_unit_interval(phi);
          if (type == LimiterType::None) CHECK(phi(0, 0) == 1.0);
        }
      }
    }
  }
}

/// compute_gradients_and_limiters() against compute_gradients() then compute_limiters(): the
/// fused pass must give the same bits, gradients and limiter values alike.
template <int Dim>
void check_fused_pass(const DeviceMesh<Dim>& m, const PrimitiveView<Dim>& w) {
  for (GradientMethod method :
       {GradientMethod::CorrectedGreenGauss, GradientMethod::PlainGreenGauss,
        GradientMethod::WeightedLeastSquares}) {
    const auto op = make_gradient_operator(m, method);
    for (LimiterType type :
         {LimiterType::None, LimiterType::BarthJespersen, LimiterType::Venkatakrishnan,
          LimiterType::VenkatakrishnanWang, LimiterType::VanAlbada}) {
      INFO(Dim << "-D, " << to_string(method) << " " << to_string(type));
      const auto limiter = make_limiter(m, type, LimiterOptions{});
      GradientField<Dim, Space> grad_apart("test::grad_apart", m.node_count);
      GradientField<Dim, Space> grad_fused("test::grad_fused", m.node_count);
      LimiterField<Dim, Space> phi_apart("test::phi_apart", m.node_count);
      LimiterField<Dim, Space> phi_fused("test::phi_fused", m.node_count);
      compute_gradients(op, m, w, grad_apart);
      compute_limiters(limiter, m, w, grad_apart, phi_apart);
      compute_gradients_and_limiters(op, limiter, m, w, grad_fused, phi_fused);
      const auto ga = to_host(grad_apart), gf = to_host(grad_fused);
      const auto pa = to_host(phi_apart), pf = to_host(phi_fused);
      CHECK(std::memcmp(ga.data(), gf.data(), ga.span() * sizeof(double)) == 0);
      CHECK(std::memcmp(pa.data(), pf.data(), pa.span() * sizeof(double)) == 0);
    }
  }
}

TEST_CASE("gradients and limiter in one pass give the bits of the two passes", "[unit]") {
  const auto m2 = device_mesh<2>(prepared_mesh("rectangle(nx=10,ny=10,type=mixed)", 0.3));
  check_fused_pass<2>(m2, sample(m2, StepField<2>()));
  check_fused_pass<2>(m2, sample(m2, SineField<2>()));
  const auto m3 = device_mesh<3>(prepared_mesh("box(type=mixed,nx=4,ny=4,nz=4)", 0.3));
  check_fused_pass<3>(m3, sample(m3, StepField<3>()));
  // Nodes with more edges than the fused pass keeps for its limiter pass (16): the capsule's
  // axis, where its segments meet, takes the path that finds the neighbours again.
  const auto axis = device_mesh<3>(
      prepared_mesh("capsule3d(surface_cells=16,normal_cells=4,quad_layers=2,segments=8)"));
  const auto offsets = to_host(axis.node_edge_offsets);
  Index most = 0;
  for (Index i = 0; i < axis.node_count; ++i) {
    most = std::max(most, offsets(i + 1) - offsets(i));
  }
  REQUIRE(most > 16);
  check_fused_pass<3>(axis, sample(axis, StepField<3>()));
  check_fused_pass<3>(axis, sample(axis, SineField<3>()));
}

TEST_CASE("limiter factors: published formulas, limits and names", "[unit]") {
  // Barth-Jespersen: the increment is clipped to the bound on its side.
  CHECK(barth_jespersen_factor(2.0, 1.0, -3.0) == 0.5);
  CHECK(barth_jespersen_factor(-2.0, 1.0, -3.0) == 1.0);
  CHECK(barth_jespersen_factor(-4.0, 1.0, -3.0) == 0.75);
  CHECK(barth_jespersen_factor(0.0, 0.0, 0.0) == 1.0);
  CHECK(barth_jespersen_factor(1e-17, 0.0, -1.0) == 0.0);         // textbook: round-off vs 0
  CHECK(barth_jespersen_factor(1e-17, 0.0, -1.0, 1e-10) == 1.0);  // guarded
  // Venkatakrishnan at eps = 0 and D+ = D-: (1 + 2) / (1 + 2 + 1) = 3/4; at a local extremum
  // (D+ = 0) phi = eps^2 / (2 D-^2 + eps^2); clipped to 1 for large D+/D-.
  CHECK(venkatakrishnan_factor(1.0, 1.0, -1.0, 0.0) == Approx(0.75));
  CHECK(venkatakrishnan_factor(-1.0, 1.0, -1.0, 0.0) == Approx(0.75));
  CHECK(venkatakrishnan_factor(1.0, 0.0, -1.0, 2.0) == Approx(0.5));
  CHECK(venkatakrishnan_factor(1.0, 3.0, -1.0, 0.0) == 1.0);
  CHECK(venkatakrishnan_factor(0.0, 0.0, 0.0, 0.0) == 1.0);
  for (LimiterType t : {LimiterType::None, LimiterType::BarthJespersen,
                        LimiterType::Venkatakrishnan, LimiterType::VenkatakrishnanWang}) {
    CHECK(limiter_type_from_name(to_string(t)) == t);
  }
  CHECK_FALSE(limiter_type_from_name("minmod").has_value());
  const auto m = device_mesh<2>(prepared_mesh("rectangle(nx=2,ny=2,type=quad)"));
  LimiterOptions bad;
  bad.venkatakrishnan_k = 0.0;
  CHECK_THROWS_AS(make_limiter(m, LimiterType::Venkatakrishnan, bad), std::invalid_argument);
  CHECK_NOTHROW(make_limiter(m, LimiterType::BarthJespersen, bad));
  // A reference length replaces the local cell size: eps^2 = (K L)^3 at every node.
  LimiterOptions reference;
  reference.venkatakrishnan_k = 2.0;
  reference.venkatakrishnan_length = 0.5;
  const auto with_length = make_limiter(m, LimiterType::Venkatakrishnan, reference);
  const auto eps2 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), with_length.epsilon2);
  for (std::size_t i = 0; i < eps2.extent(0); ++i) CHECK(eps2(i) == 1.0);
  const auto local = make_limiter(m, LimiterType::Venkatakrishnan, LimiterOptions{});
  const auto eps2_local = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), local.epsilon2);
  CHECK(eps2_local(0) != eps2_local(4));  // corner and centre dual cells differ in size
  LimiterOptions bad_guard;
  bad_guard.barth_jespersen_roundoff = -1.0;
  CHECK_THROWS_AS(make_limiter(m, LimiterType::BarthJespersen, bad_guard), std::invalid_argument);
}

namespace {

template <int Dim>
void require_exact_midpoints(const std::string& source, double jitter,
                             LimiterType edge = LimiterType::None) {
  const auto m = device_mesh<Dim>(prepared_mesh(source, jitter));
  const HostMesh<Dim> h(m);
  // Density and pressure shifted to stay positive on the whole (NACA: 30-chord) domain, so
  // that the positivity fallback stays out of the way.
  const auto f = [](const std::array<double, Dim>& x, int v) {
    return LinearField<Dim>()(x, v) + (v == 0 || v == Dim + 1 ? 100.0 : 0.0);
  };
  const auto w = sample(m, f);
  const auto grad = gradients_of(m, w);
  const auto phi = limiter_of(m, LimiterType::None, w, grad);
  const auto edge_limiter = make_limiter(m, edge, LimiterOptions{});
  const auto second = edge_states(m, ReconstructionOrder::Second, w, grad, phi,
                                  edge == LimiterType::VanAlbada ? &edge_limiter : nullptr);
  const auto first = edge_states(m, ReconstructionOrder::First, w, grad, phi);
  const auto left = to_host(second.left), right = to_host(second.right);
  const auto left1 = to_host(first.left), right1 = to_host(first.right);
  const auto wh = to_host(w);
  CHECK(second.first_order_edges == 0);
  double worst = 0.0;
  for (Index e = 0; e < h.edge_count; ++e) {
    const Index i = h.edge_nodes(e, 0), j = h.edge_nodes(e, 1);
    std::array<double, Dim> mid;
    for (int k = 0; k < Dim; ++k) mid[k] = 0.5 * (h.x(i, k) + h.x(j, k));
    for (int v = 0; v < Dim + 2; ++v) {
      const double exact = f(mid, v);
      const double scale = std::abs(wh(i, v)) + std::abs(wh(j, v));
      worst = std::max(worst, std::abs(left(e, v) - exact) / scale);
      worst = std::max(worst, std::abs(right(e, v) - exact) / scale);
      REQUIRE(left1(e, v) == wh(i, v));
      REQUIRE(right1(e, v) == wh(j, v));
    }
  }
  INFO(source << " jitter " << jitter << " " << to_string(edge)
              << ": worst relative midpoint error " << worst);
  CHECK(worst <= 1e-12);
}

}  // namespace

TEST_CASE("MUSCL states of linear fields are exact at the edge midpoint", "[unit]") {
  require_exact_midpoints<2>("rectangle(nx=7,ny=5,type=mixed)", 0.3);
  require_exact_midpoints<2>("naca(digits=0012,level=coarse)", 0.0);
  require_exact_midpoints<3>("box(nx=4,ny=3,nz=5,type=hex)", 0.12);
  require_exact_midpoints<3>("box(nx=4,ny=3,nz=6,type=mixed)", 0.12);
  require_exact_midpoints<2>("rectangle(nx=7,ny=5,type=mixed)", 0.3, LimiterType::VanAlbada);
  require_exact_midpoints<2>("naca(digits=0012,level=coarse)", 0.0, LimiterType::VanAlbada);
  require_exact_midpoints<3>("box(nx=4,ny=3,nz=6,type=mixed)", 0.12, LimiterType::VanAlbada);
}

TEST_CASE("van Albada's average is a smooth convex combination of its differences", "[unit]") {
  // A convex combination of a and b with weights (b^2 + e) and (a^2 + e): within [a, b].
  for (double a : {-3.0, -1.0, -0.1, 0.0, 0.2, 1.0, 4.0}) {
    for (double b : {-2.0, -0.5, 0.0, 0.3, 1.0, 5.0}) {
      for (double e : {1e-12, 1e-3, 1.0}) {
        INFO("a " << a << " b " << b << " eps^2 " << e);
        const double va = van_albada_average(a, b, e);
        CHECK(va >= std::min(a, b) - 1e-15);
        CHECK(va <= std::max(a, b) + 1e-15);
      }
    }
  }
  // Equal differences pass unchanged; opposite ones cancel; eps^2 >> a^2, b^2 gives the mean.
  CHECK(van_albada_average(0.7, 0.7, 1e-3) == Approx(0.7).epsilon(1e-15));
  CHECK(van_albada_average(0.7, -0.7, 1e-3) == 0.0);
  CHECK(van_albada_average(0.2, 1.0, 1e8) == Approx(0.6).epsilon(1e-8));
  // At an extremum (b -> 0) the limited difference falls smoothly: the one-sided derivatives
  // in b agree (what the Newton-Krylov iteration needs), unlike a min()-based limiter.
  const double h = 1e-6, a = 0.5, e = 1e-4;
  const double left = (van_albada_average(a, 0.0, e) - van_albada_average(a, -h, e)) / h;
  const double right = (van_albada_average(a, h, e) - van_albada_average(a, 0.0, e)) / h;
  CHECK(left == Approx(right).epsilon(1e-4));
  CHECK(van_albada_average(0.0, 0.0, 0.0) == 0.0);
}

TEST_CASE("van Albada edge states of a step stay within their bound, unlike unlimited MUSCL",
          "[unit]") {
  const auto m = device_mesh<2>(prepared_mesh("rectangle(nx=24,ny=24,type=mixed)", 0.3));
  const HostMesh<2> h(m);
  const auto w = sample(m, StepField<2>());
  const auto grad = gradients_of(m, w);
  const auto none = limiter_of(m, LimiterType::None, w, grad);
  LimiterOptions sharp;
  sharp.venkatakrishnan_k = 0.1;  // eps^2 = (0.1 dx)^3, far below the jump squared
  const auto van_albada = make_limiter(m, LimiterType::VanAlbada, sharp);
  const auto unlimited = edge_states(m, ReconstructionOrder::Second, w, grad, none);
  const auto limited = edge_states(m, ReconstructionOrder::Second, w, grad, none, &van_albada);
  const auto wh = to_host(w);
  // The largest excursion of an edge state outside the range of the edge's two node values,
  // relative to the jump.
  const auto overshoot = [&](const auto& result) {
    const auto left = to_host(result.left), right = to_host(result.right);
    double worst = 0.0;
    for (Index e = 0; e < h.edge_count; ++e) {
      const Index i = h.edge_nodes(e, 0), j = h.edge_nodes(e, 1);
      for (int v = 0; v < 4; ++v) {
        const double lo = std::min(wh(i, v), wh(j, v)), hi = std::max(wh(i, v), wh(j, v));
        const double jump = 0.875 + 2.0 * v;
        for (double s : {left(e, v), right(e, v)}) {
          worst = std::max(worst, std::max(lo - s, s - hi) / jump);
        }
      }
    }
    return worst;
  };
  const double free = overshoot(unlimited), bounded = overshoot(limited);
  INFO("unlimited overshoot " << free << ", van Albada " << bounded);
  // van Albada's bound: with D = W_j - W_i and the upwind difference a = -t D (t > 0, an
  // extremum), va = D t (t - 1) / (1 + t^2) at eps = 0, most negative at t = sqrt(2) - 1, where
  // W_L - W_i = va / 2 = -(sqrt(2) - 1) / 4 D: no state leaves its edge's range by more than
  // 0.1036 of the edge's jump (eps > 0 only shrinks the excursion).
  const double bound = (std::sqrt(2.0) - 1.0) / 4.0;
  CHECK(free > 4.0 * bound);
  CHECK(bounded <= bound * (1.0 + 1e-9));
}

TEST_CASE("positivity fallback returns an edge to first order and is counted", "[unit]") {
  SECTION("the inline helper") {
    const Primitive<2> wi{1.0, {0.1, 0.2}, 0.1};
    const Primitive<2> wj{0.9, {0.3, -0.2}, 0.05};
    NodeGradient<2> gi{}, gj{};
    gi.g[3][0] = -1.0;  // dp/dx strong enough that p_L = 0.1 - 0.5 * 0.4 < 0
    NodeLimiter<2> ones{{1.0, 1.0, 1.0, 1.0}};
    const Vector<2> dx{{0.4, 0.0}};
    MusclStates<2> s = muscl_states(ReconstructionOrder::Second, dx, wi, wj, gi, gj, ones, ones);
    CHECK(s.left.p == Approx(-0.1));
    CHECK(apply_positivity_fallback(s, wi, wj));
    CHECK(s.left.p == wi.p);
    CHECK(s.left.rho == wi.rho);
    CHECK(s.right.p == wj.p);
    CHECK(s.right.u[0] == wj.u[0]);
    // Within bounds nothing changes.
    MusclStates<2> t = muscl_states(ReconstructionOrder::Second, dx, wi, wj, gj, gj, ones, ones);
    CHECK_FALSE(apply_positivity_fallback(t, wi, wj));
    CHECK(t.left.p == wi.p);
  }
  SECTION("the edge-state functor on a mesh") {
    // p = 1e-3 + max(0, x - 1/2), a hinge: the nodes on x = 1/2 see the slope of their right
    // neighbours in their gradient and extrapolate it to the left, below zero.
    const auto m = device_mesh<2>(prepared_mesh("rectangle(nx=16,ny=16,type=tri)"));
    const auto w = sample(m, [](const std::array<double, 2>& x, int v) {
      return v == 3 ? 1e-3 + std::max(0.0, x[0] - 0.5) : 1.0 + 0.1 * v;
    });
    const auto grad = gradients_of(m, w);
    const auto none = limiter_of(m, LimiterType::None, w, grad);
    const auto unlimited = edge_states(m, ReconstructionOrder::Second, w, grad, none);
    CHECK(unlimited.first_order_edges > 0);
    const auto flags = to_host(unlimited.flags);
    const auto left = to_host(unlimited.left), right = to_host(unlimited.right);
    const auto wh = to_host(w);
    const HostMesh<2> h(m);
    Index flagged = 0;
    for (Index e = 0; e < h.edge_count; ++e) {
      const bool first_order =
          left(e, 3) == wh(h.edge_nodes(e, 0), 3) && right(e, 3) == wh(h.edge_nodes(e, 1), 3);
      if (flags(e) != 0) REQUIRE(first_order);
      CHECK(left(e, 3) > 0.0);
      CHECK(right(e, 3) > 0.0);
      flagged += flags(e);
    }
    CHECK(flagged == unlimited.first_order_edges);
    // Barth-Jespersen keeps the states within the (positive) node values: nothing to fall
    // back from.
    const auto bj = limiter_of(m, LimiterType::BarthJespersen, w, grad);
    CHECK(edge_states(m, ReconstructionOrder::Second, w, grad, bj).first_order_edges == 0);
  }
}

TEMPLATE_LIST_TEST_CASE("limiters and MUSCL states are bitwise identical on every backend",
                        "[unit]", redyn::EnabledExecutionSpaces) {
  const auto bits = [](auto space, const redyn::mesh::PreparedZone& p, auto dim) {
    using ExecSpace = decltype(space);
    constexpr int Dim = decltype(dim)::value;
    const auto m = device_mesh<Dim, ExecSpace>(p);
    std::vector<double> out;
    const auto append = [&out](const auto& view) {
      const auto h = to_host(view);
      out.insert(out.end(), h.data(), h.data() + h.size());
    };
    for (const auto& w : {sample(m, StepField<Dim>()), sample(m, SineField<Dim>())}) {
      const auto grad = gradients_of(m, w, GradientMethod::WeightedLeastSquares);
      for (LimiterType type : {LimiterType::BarthJespersen, LimiterType::Venkatakrishnan}) {
        const auto phi = limiter_of(m, type, w, grad);
        append(phi);
        const auto states = edge_states(m, ReconstructionOrder::Second, w, grad, phi);
        append(states.left);
        append(states.right);
      }
      const auto none = limiter_of(m, LimiterType::None, w, grad);
      const auto van_albada = make_limiter(m, LimiterType::VanAlbada, LimiterOptions{});
      const auto states = edge_states(m, ReconstructionOrder::Second, w, grad, none, &van_albada);
      append(states.left);
      append(states.right);
    }
    return out;
  };
  require_bitwise_identical_backends<TestType>(bits);
}
