// Benchmark: second-order Roe residual + SSP-RK3 step on a large 2-D hybrid or 3-D mixed mesh,
// as node-stage updates per second, against the memory-bandwidth bound: the bytes one
// node-stage must move (counted from the data structures each kernel streams) and a STREAM
// triad (McCalpin) measured by this benchmark on the same machine and backend.
// Prints one JSON object. Threads: Kokkos' (OMP_NUM_THREADS), see perf/run_flow_step.sh.
#include "dynamics/flow_solver.hpp"
#include "kernels/kokkos_compat.hpp"
#include "kernels/riemann/roe.hpp"
#include "mesh/generators/generator_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace {

using Space = Kokkos::DefaultExecutionSpace;
using redyn::mesh::Index;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Best of `repeats` STREAM triads a = b + s c over `n` doubles: bytes per second (3 arrays of
/// 8 bytes per element; write-allocate traffic not counted, as STREAM reports it).
double stream_triad_bandwidth(Index n, int repeats) {
  Kokkos::View<double*, Space::memory_space> a("stream::a", n), b("stream::b", n),
      c("stream::c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    Kokkos::fence();
    const auto t0 = std::chrono::steady_clock::now();
    Kokkos::parallel_for(
        "stream::triad", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(const Index i) { a(i) = b(i) + 3.0 * c(i); });
    Kokkos::fence();
    best = std::max(best, 24.0 * n / seconds_since(t0));
  }
  return best;
}

/// Bytes one node-stage streams, per kernel, assuming each array element is moved once per
/// kernel (perfect reuse of node data within a kernel): a lower bound on the traffic. Wave
/// speeds and local time steps are computed only at the first of the three SSP-RK3 stages (the
/// later stages use the step's dt), so their arrays count a third per stage.
template <int Dim>
double bytes_per_node_stage(double edges_per_node, double boundary_per_node) {
  constexpr double nv = Dim + 2, d = 8.0, idx = 4.0;
  constexpr double t = 1.0 / 3.0;  // share of the stages with wave speeds and time steps
  const double e = edges_per_node, b = boundary_per_node;
  double bytes = 0.0;
  bytes += 2 * nv * d;                                      // primitives: read U, write W
  bytes += nv * d + nv * Dim * d + Dim * Dim * d            // gradients + limiter (one pass): W,
           + 2 * e * (idx + Dim * d) + idx                  //   write grad, B^-1, node edges, edge
           + nv * d + d + Dim * d;                          //   vectors, offsets; write phi, eps^2,
                                                            //   coordinates
  bytes += e * (2 * idx + Dim * d + nv * d + t * d + idx);  // edge fluxes: nodes, normal, write F,
                                                            //   wave speed, fallback flag
  bytes += Dim * d + nv * d + nv * Dim * d + nv * d;        //   node x, W, grad, phi (once)
  bytes += b * (idx + Dim * d + nv * d + t * d);            // boundary fluxes
  bytes += 2 * e * (idx + nv * d + t * d) + 2 * idx         // gather: edge list, fluxes, speeds,
           + nv * d + t * 2 * d                             //   write R, volume and dt;
           + b * (idx + nv * d + t * d);                    //   boundary
  bytes += 3 * nv * d + nv * d + 2 * d;  // update: U0, U, R (read), U (write), V, dt
  return bytes;
}

template <int Dim>
int run(const std::string& spec, int steps) {
  using namespace redyn;
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones.at(0), spec);
  dynamics::FlowCase c;
  c.source = spec;
  c.freestream.mach = 0.5;
  c.freestream.alpha_deg = 3.0;
  c.numerics.order = 2;
  c.numerics.gradient = dynamics::NumericsSettings::Gradient::GreenGauss;
  c.numerics.limiter = dynamics::NumericsSettings::Limiter::Venkatakrishnan;
  for (const auto& p : zone.zone.patches)
    c.boundaries[p.name].kind = dynamics::BoundarySettings::Kind::Farfield;
  c.initial.kind = dynamics::InitialSettings::Kind::IsentropicVortex;
  c.initial.vortex_center = {0.5, 0.5, 0.5};
  c.initial.vortex_radius = 0.05;
  dynamics::FlowSolver<Dim, Space, kernels::RoeFlux> solver(c, zone, kernels::RoeFlux{});
  solver.step_time_accurate(0.8, 0.0);  // warm-up
  Kokkos::fence();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) solver.step_time_accurate(0.8, 0.0);
  Kokkos::fence();
  const double seconds = seconds_since(t0);
  const double nodes = zone.zone.node_count();
  const double updates = nodes * 3.0 * steps / seconds;
  const double edges_per_node = static_cast<double>(zone.metrics.edges.size()) / nodes;
  const double boundary_per_node = solver.device_mesh().boundary_entry_count / nodes;
  const double bytes = bytes_per_node_stage<Dim>(edges_per_node, boundary_per_node);
  const double bandwidth =
      stream_triad_bandwidth(std::max<Index>(20'000'000, 4 * zone.zone.node_count()), 10);
  const double bound = bandwidth / bytes;
  fmt::print(
      "{{\"spec\": \"{}\", \"dimension\": {}, \"threads\": {}, \"nodes\": {}, \"edges\": {},\n"
      " \"steps\": {}, \"seconds\": {:.3f}, \"node_stage_updates_per_second\": {:.4g},\n"
      " \"bytes_per_node_stage\": {:.0f}, \"stream_triad_bytes_per_second\": {:.4g},\n"
      " \"bandwidth_bound_updates_per_second\": {:.4g}, \"fraction_of_bound\": {:.3f}}}\n",
      spec, Dim, redyn::compat::concurrency(Space()), zone.zone.node_count(),
      zone.metrics.edges.size(), steps, seconds, updates, bytes, bandwidth, bound, updates / bound);
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  const std::string which = argc > 1 ? argv[1] : "2d";
  const int steps = argc > 2 ? std::stoi(argv[2]) : 10;
  if (which == "2d") return run<2>("rectangle(nx=1000,ny=1000,type=mixed)", steps);
  return run<3>("box(type=mixed,nx=100,ny=100,nz=100)", steps);
}
