// Benchmark: classical Chimera donor search on a moving overlapping pair of 3-D grids (>= 1
// million nodes in total) and the common-surface overlap update, as one JSON object. Every node
// of the inner grid is a receiver; the first search has no previous donors (bin search), the
// following steps move the inner grid (rotation + translation of about a third of a cell) and
// start from the previous donors (neighbour walk). Also timed: the whole assemble_overset()
// (hole cut, fringe layers, donor search of the outer fringe) and update_interface_overlap() of
// a displaced 3-D common surface. Thread count is Kokkos' (OMP_NUM_THREADS, see
// perf/run_chimera_donor.sh).
#include "chimera/chimera.hpp"
#include "kernels/kokkos_compat.hpp"
#include "mesh/generators/generator_spec.hpp"
#include "mesh/prepared_zone.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <string>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using redyn::mesh::Index;
using Space = Kokkos::DefaultExecutionSpace;

/// x <- R_z(angle) (x - c) + c + shift, on the device.
void move(const redyn::mesh::DeviceMesh<3, Space>& m, double angle, double shift) {
  const auto x = m.coordinates;
  const double c = std::cos(angle), s = std::sin(angle);
  Kokkos::parallel_for(
      "bench::move", Kokkos::RangePolicy<Space>(0, m.node_count), KOKKOS_LAMBDA(const Index i) {
        const double x0 = x(i, 0), y0 = x(i, 1);
        x(i, 0) = c * x0 - s * y0 + shift;
        x(i, 1) = s * x0 + c * y0 - 0.5 * shift;
        x(i, 2) += 0.25 * shift;
      });
}

}  // namespace

int main(int argc, char* argv[]) {
  const std::string outer_spec =
      argc > 1 ? argv[1] : "box(x0=-1,x1=1,y0=-1,y1=1,z0=-1,z1=1,nx=80,ny=80,nz=80,type=mixed)";
  const std::string inner_spec =
      argc > 2 ? argv[2]
               : "box(x0=-0.5,x1=0.5,y0=-0.5,y1=0.5,z0=-0.5,z1=0.5,nx=80,ny=80,nz=80,type=mixed)";
  const int steps = argc > 3 ? std::stoi(argv[3]) : 5;
  Kokkos::ScopeGuard kokkos(argc, argv);
  using namespace redyn;
  {
    const auto t_build = std::chrono::steady_clock::now();
    const mesh::PreparedZone outer =
        mesh::prepare_zone(mesh::generate_mesh(outer_spec).zones.at(0), outer_spec);
    const mesh::PreparedZone inner =
        mesh::prepare_zone(mesh::generate_mesh(inner_spec).zones.at(0), inner_spec);
    auto m0 = mesh::make_device_mesh<3, Space>(outer.zone, outer.metrics);
    auto m1 = mesh::make_device_mesh<3, Space>(inner.zone, inner.metrics);
    std::vector<std::string> patches;
    for (const auto& p : inner.zone.patches) {
      patches.push_back(p.name);
    }
    auto a = chimera::build_overset_assembly(outer.zone, m0, {"background", {}, {}}, inner.zone, m1,
                                             {"inner", {}, patches});
    const double build_seconds = seconds_since(t_build);

    // Every inner node a receiver.
    chimera::OversetGrid<3, Space>& receiver = a.grids[1];
    chimera::mark_holes_and_fringes(a.grids[0], m0, a.grids[1], m1.coordinates, a.settings);
    chimera::mark_holes_and_fringes(a.grids[1], m1, a.grids[0], m0.coordinates, a.settings);
    const auto receivers = receiver.receivers;
    Kokkos::parallel_for(
        REDYN_LABEL("bench::all_receivers"), Kokkos::RangePolicy<Space>(0, m1.node_count),
        KOKKOS_LAMBDA(const Index i) { receivers(i) = i; });
    receiver.receiver_count = m1.node_count;
    const double h = 1.0 / 80;
    Kokkos::fence();
    auto t0 = std::chrono::steady_clock::now();
    const auto cold =
        chimera::search_donors(receiver, m1.coordinates, a.grids[0], m0.coordinates, a.settings);
    Kokkos::fence();
    const double cold_seconds = seconds_since(t0);
    double warm_seconds = 0.0;
    Index warm_walk = 0, warm_bin = 0, warm_orphans = 0;
    for (int s = 0; s < steps; ++s) {
      move(m1, 0.2 * std::acos(-1.0) / 180.0, 0.3 * h);
      Kokkos::fence();
      t0 = std::chrono::steady_clock::now();
      const auto f =
          chimera::search_donors(receiver, m1.coordinates, a.grids[0], m0.coordinates, a.settings);
      Kokkos::fence();
      warm_seconds += seconds_since(t0);
      warm_walk += f[0];
      warm_bin += f[1];
      warm_orphans += f[2];
    }
    // The whole assembly (outer fringe of the inner grid as receivers).
    t0 = std::chrono::steady_clock::now();
    std::array<chimera::OversetGridReport, 2> report{};
    for (int s = 0; s < steps; ++s) {
      move(m1, 0.2 * std::acos(-1.0) / 180.0, 0.3 * h);
      report = chimera::assemble_overset(a, m0, m1);
    }
    Kokkos::fence();
    const double assemble_seconds = seconds_since(t0) / steps;

    // Common-surface overlap: the inner box's xmax face against a displaced box's xmin face.
    const std::string face_spec =
        "box(x0=0.5,x1=0.7,y0=-0.52,y1=0.49,z0=-0.51,z1=0.5,nx=2,ny=91,"
        "nz=93,type=tet)";
    const mesh::PreparedZone side =
        mesh::prepare_zone(mesh::generate_mesh(face_spec).zones.at(0), face_spec);
    auto m2 = mesh::make_device_mesh<3, Space>(side.zone, side.metrics);
    auto iface = chimera::build_common_surface_interface<3, Space>("bench", inner.zone, m1, "xmax",
                                                                   side.zone, m2, "xmin");
    // Undo the inner grid's motion for the surface test by using fresh coordinates.
    auto m1_fresh = mesh::make_device_mesh<3, Space>(inner.zone, inner.metrics);
    chimera::InterfaceReport ir =
        chimera::update_interface_overlap(iface, m1_fresh.coordinates, m2.coordinates);
    Kokkos::fence();
    t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) {
      ir = chimera::update_interface_overlap(iface, m1_fresh.coordinates, m2.coordinates);
    }
    Kokkos::fence();
    const double overlap_seconds = seconds_since(t0) / steps;

    const double nodes = m0.node_count + m1.node_count;
    fmt::print(
        "{{\"outer\": \"{}\", \"inner\": \"{}\", \"threads\": {}, \"nodes\": {}, "
        "\"donor_elements\": {}, \"receivers\": {}, \"build_seconds\": {:.2f},\n"
        " \"cold\": {{\"seconds\": {:.4f}, \"receivers_per_second\": {:.4g}, \"bin\": {}, "
        "\"orphans\": {}}},\n"
        " \"moving\": {{\"steps\": {}, \"seconds_per_step\": {:.4f}, \"receivers_per_second\": "
        "{:.4g}, \"walk\": {}, \"bin\": {}, \"orphans\": {}}},\n"
        " \"assemble_overset\": {{\"seconds_per_step\": {:.4f}, \"receivers\": {}, \"orphans\": "
        "{}}},\n"
        " \"interface_overlap\": {{\"entries_a\": {}, \"entries_b\": {}, \"sub_faces\": {}, "
        "\"coverage_a\": {:.15f}, \"seconds_per_update\": {:.4f}}}}}\n",
        outer_spec, inner_spec, compat::concurrency(Space()), nodes, a.grids[0].element_count,
        m1.node_count, build_seconds, cold_seconds, m1.node_count / cold_seconds, cold[1], cold[2],
        steps, warm_seconds / steps, steps * double(m1.node_count) / warm_seconds, warm_walk,
        warm_bin, warm_orphans, assemble_seconds, report[1].receivers, report[1].orphans,
        ir.entries_a, ir.entries_b, ir.sub_faces, ir.coverage_a, overlap_seconds);
  }
  return 0;
}
