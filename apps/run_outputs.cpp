#include "apps/run_outputs.hpp"

#include "apps/atomic_file.hpp"
#include "mesh/io/cgns_time_series.hpp"
#include "mesh/io/cgns_writer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace redyn::apps {
namespace {

const char* momentum_names[3] = {"res_rhou", "res_rhov", "res_rhow"};

std::vector<std::string> load_patch_names(const dynamics::FlowCase& c) {
  if (!c.loads.patches.empty()) return c.loads.patches;
  std::vector<std::string> names;
  for (const auto& [name, b] : c.boundaries) {
    if (b.kind == dynamics::BoundarySettings::Kind::SlipWall) names.push_back(name);
  }
  return names;
}

}  // namespace

HistoryWriter::HistoryWriter(const std::string& path) : m_path(path), m_out(path) {
  if (!m_out) throw std::runtime_error(path + ": cannot write");
}

void HistoryWriter::write(const dynamics::StepRecord& r) {
  const int dim = static_cast<int>(r.residual.size()) - 2;
  if (!m_header_written) {
    std::string header = "step,time,dt,cfl,res_rho";
    for (int k = 0; k < dim; ++k) header += std::string(",") + momentum_names[k];
    header += ",res_E,res_rho_rel";
    for (int k = 0; k < dim; ++k) header += std::string(",") + momentum_names[k] + "_rel";
    header += ",res_E_rel,first_order_edges,relaxed_nodes,fallback_nodes";
    if (r.newton_krylov) header += ",linear_iterations,linear_drop,relaxation";
    if (r.dual_time) header += ",inner_iterations,inner_residual_drop";
    if (r.has_body) {
      header += ",held,alpha_deg,x,y,z,u,v,w,phi_deg,theta_deg,psi_deg,p,q,r";
    }
    if (r.chimera) {
      header +=
          ",hole_nodes,receivers,orphans,unpartnered,coverage_min,defect_mass,defect_momentum,"
          "defect_energy";
    }
    for (const auto& [name, value] : r.coefficients) header += "," + name;
    m_out << header << '\n';
    m_header_written = true;
  }
  std::string row = fmt::format("{},{:.17g},{:.17g},{:.6g}", r.step, r.time, r.dt, r.cfl);
  for (double x : r.residual) row += fmt::format(",{:.17g}", x);
  for (double x : r.residual_relative) row += fmt::format(",{:.17g}", x);
  row += fmt::format(",{},{},{}", r.first_order_edges, r.relaxed_nodes, r.fallback_nodes);
  if (r.newton_krylov) {
    row += fmt::format(",{},{:.6g},{:.6g}", r.linear_iterations, r.linear_drop, r.relaxation);
  }
  if (r.dual_time) row += fmt::format(",{},{:.6g}", r.inner_iterations, r.inner_residual_drop);
  if (r.has_body) {
    row += fmt::format(",{},{:.17g}", r.held ? 1 : 0, r.alpha_deg);
    for (const auto* v : {&r.position, &r.velocity, &r.euler_deg, &r.rates}) {
      for (double x : *v) row += fmt::format(",{:.17g}", x);
    }
  }
  if (r.chimera) {
    row += fmt::format(",{},{},{},{},{:.17g},{:.6g},{:.6g},{:.6g}", r.hole_nodes, r.receivers,
                       r.orphans, r.unpartnered, r.coverage_min, r.defect_mass, r.defect_momentum,
                       r.defect_energy);
  }
  for (const auto& [name, value] : r.coefficients) row += fmt::format(",{:.17g}", value);
  m_out << row << '\n';
  m_out.flush();
  if (!m_out) throw std::runtime_error(m_path + ": write failed");
}

namespace {

nlohmann::ordered_json summary_json(const dynamics::FlowCase& c, int dimension, std::size_t edges,
                                    const dynamics::RunResult& r) {
  nlohmann::ordered_json j;
  j["case"] = c.name;
  j["dimension"] = dimension;
  nlohmann::ordered_json coefficients = nlohmann::ordered_json::object();
  for (const auto& [name, value] : r.coefficients) coefficients[name] = value;
  j["coefficients"] = coefficients;
  j["iterations"] = r.iterations;
  j["time"] = r.time;
  j["residual_drop_orders"] = r.residual_drop_orders;
  j["converged"] = r.converged;
  j["stop_reason"] = r.stop_reason;
  if (!r.error.empty()) j["error"] = r.error;
  j["positivity_fallbacks"] = r.positivity_fallbacks;
  j["a_posteriori_fallbacks"] = r.a_posteriori_fallbacks;
  j["a_posteriori_vacuum_floors"] = r.a_posteriori_vacuum_floors;
  j["wall_seconds"] = r.wall_seconds;
  j["nodes"] = r.nodes;
  j["edges"] = edges;
  j["node_stage_updates_per_second"] = r.node_stage_updates_per_second;
  j["freestream_pressure"] = r.freestream_pressure;
  j["dynamic_pressure"] = r.dynamic_pressure;
  if (c.motion.enabled || !c.grids.empty() ||
      c.time.unsteady_scheme == dynamics::TimeSettings::UnsteadyScheme::DualTime) {
    nlohmann::ordered_json cost;
    cost["residual_evaluations"] = r.residual_evaluations;
    cost["inner_iterations"] = r.total_inner_iterations;
    cost["held_steps"] = r.held_steps;
    cost["held_seconds"] = r.held_seconds;
    cost["coupling_seconds"] = r.coupling_seconds;
    cost["grid_motion_seconds"] = r.grid_motion_seconds;
    cost["coupling_fraction"] = r.wall_seconds > 0.0 ? r.coupling_seconds / r.wall_seconds : 0.0;
    j["moving"] = cost;
  }
  if (r.periodicity) {
    nlohmann::ordered_json p;
    p["periods"] = r.periodicity->periods;
    p["change"] = r.periodicity->change ? nlohmann::ordered_json(*r.periodicity->change)
                                        : nlohmann::ordered_json();
    p["tolerance"] = c.motion.forced.periodicity.tolerance;
    p["periodic"] = r.periodicity->periodic;
    j["periodicity"] = p;
  }
  return j;
}

}  // namespace

void write_summary(const std::string& path, const dynamics::FlowCase& c,
                   const mesh::PreparedZone& zone, const dynamics::RunResult& r) {
  const nlohmann::ordered_json j =
      summary_json(c, zone.zone.dimension, zone.metrics.edges.size(), r);
  write_file_atomically(path, j.dump(2) + "\n");
}

void write_surface(const std::string& path, const dynamics::FlowCase& c,
                   const mesh::PreparedZone& zone, const dynamics::SolutionSnapshot& s,
                   const dynamics::RunResult& r) {
  const std::vector<std::string> names = load_patch_names(c);
  std::string out = "x,y,z,p,cp,patch\n";
  for (const mesh::PatchDualFaces& patch : zone.metrics.patches) {
    if (std::find(names.begin(), names.end(), patch.name) == names.end()) continue;
    for (mesh::Index node : patch.nodes) {
      mesh::Vec3 x = zone.zone.coordinates[node];
      if (!s.coordinates.empty())
        x = {s.coordinates[node][0], s.coordinates[node][1], s.coordinates[node][2]};
      const double p = s.pressure[node];
      out += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", x.x, x.y, x.z, p,
                         (p - r.freestream_pressure) / r.dynamic_pressure, patch.name);
    }
  }
  write_file_atomically(path, out);
}

namespace {

mesh::ZoneSolution fields_of(const dynamics::SolutionSnapshot& s) {
  mesh::ZoneSolution solution;
  solution.fields.push_back({"Density", s.density});
  const char* velocity[3] = {"VelocityX", "VelocityY", "VelocityZ"};
  for (int k = 0; k < s.dimension; ++k) solution.fields.push_back({velocity[k], s.velocity[k]});
  solution.fields.push_back({"Pressure", s.pressure});
  solution.fields.push_back({"Mach", s.mach});
  return solution;
}

}  // namespace

void write_solution_series(const std::string& path, const mesh::PreparedZone& zone,
                           const std::vector<dynamics::SolutionSnapshot>& frames,
                           const std::string& source) {
  mesh::Mesh m;
  m.source = source;
  m.zones.push_back(zone.zone);
  std::vector<mesh::TimeFrame> series;
  series.reserve(frames.size());
  for (const auto& s : frames) {
    mesh::TimeFrame f;
    f.time = s.time;
    f.step = s.step;
    f.coordinates = s.coordinates;
    f.solution = fields_of(s);
    series.push_back(std::move(f));
  }
  mesh::write_cgns_time_series(path, m, series);
}

void write_solution(const std::string& path, const mesh::PreparedZone& zone,
                    const dynamics::SolutionSnapshot& s, const std::string& source) {
  mesh::Mesh m;
  m.source = source;
  m.zones.push_back(zone.zone);
  mesh::ZoneSolution solution;
  solution.fields.push_back({"Density", s.density});
  const char* velocity[3] = {"VelocityX", "VelocityY", "VelocityZ"};
  for (int k = 0; k < s.dimension; ++k) solution.fields.push_back({velocity[k], s.velocity[k]});
  solution.fields.push_back({"Pressure", s.pressure});
  solution.fields.push_back({"Mach", s.mach});
  mesh::write_cgns(path, m, {solution});
}

void write_chimera_summary(const std::string& path, const dynamics::FlowCase& c,
                           const std::vector<mesh::PreparedZone>& zones,
                           const dynamics::RunResult& r) {
  std::size_t edges = 0;
  for (const auto& z : zones) edges += z.metrics.edges.size();
  nlohmann::ordered_json j = summary_json(c, zones.front().zone.dimension, edges, r);
  nlohmann::ordered_json grids = nlohmann::ordered_json::array();
  for (std::size_t g = 0; g < zones.size(); ++g) {
    nlohmann::ordered_json grid;
    grid["name"] = c.grids[g].name;
    grid["nodes"] = zones[g].zone.node_count();
    grid["edges"] = zones[g].metrics.edges.size();
    grid["motion"] = c.grids[g].moves_with_body ? "body" : "fixed";
    grids.push_back(grid);
  }
  nlohmann::ordered_json chimera;
  chimera["grids"] = grids;
  chimera["seconds"] = r.chimera_seconds;
  chimera["fraction_of_run"] = r.wall_seconds > 0.0 ? r.chimera_seconds / r.wall_seconds : 0.0;
  chimera["residual_seconds"] = r.residual_seconds;
  chimera["fraction_of_residual"] =
      r.residual_seconds > 0.0 ? r.chimera_seconds / r.residual_seconds : 0.0;
  nlohmann::ordered_json interfaces = nlohmann::ordered_json::array();
  for (const auto& i : r.chimera_report.interfaces) {
    nlohmann::ordered_json e;
    e["name"] = i.name;
    e["entries_a"] = i.entries_a;
    e["entries_b"] = i.entries_b;
    e["sub_faces"] = i.sub_faces;
    e["unpartnered_a"] = i.unpartnered_a;
    e["unpartnered_b"] = i.unpartnered_b;
    e["coverage_a"] = i.coverage_a;
    e["coverage_b"] = i.coverage_b;
    e["conserved_before"] = i.conserved_before;
    e["conserved_after"] = i.conserved_after;
    e["defect"] = i.defect;
    interfaces.push_back(e);
  }
  chimera["interfaces"] = interfaces;
  nlohmann::ordered_json overset = nlohmann::ordered_json::array();
  for (const auto& o : r.chimera_report.overset_grids) {
    nlohmann::ordered_json e;
    e["name"] = o.name;
    e["hole_nodes"] = o.hole_nodes;
    e["fringe_layer1"] = o.fringe_layer1;
    e["fringe_layer2"] = o.fringe_layer2;
    e["outer_fringe"] = o.outer_fringe;
    e["receivers"] = o.receivers;
    e["walk_donors"] = o.walk_donors;
    e["bin_donors"] = o.bin_donors;
    e["orphans"] = o.orphans;
    e["orphan_nodes"] = o.orphan_nodes;
    overset.push_back(e);
  }
  chimera["overset"] = overset;
  j["chimera"] = chimera;
  write_file_atomically(path, j.dump(2) + "\n");
}

void write_chimera_surface(const std::string& path, const dynamics::FlowCase& c,
                           const std::vector<mesh::PreparedZone>& zones,
                           const std::vector<dynamics::SolutionSnapshot>& solutions,
                           const dynamics::RunResult& r) {
  std::string out = "x,y,z,p,cp,patch,grid\n";
  for (std::size_t g = 0; g < zones.size(); ++g) {
    dynamics::FlowCase grid = c;
    grid.boundaries = c.grids[g].boundaries;
    std::vector<std::string> names;
    if (c.loads.patches.empty()) {
      names = load_patch_names(grid);
    } else {
      for (const auto& p : c.loads.patches) {
        if (grid.boundaries.count(p)) names.push_back(p);
      }
    }
    const auto& s = solutions[g];
    for (const mesh::PatchDualFaces& patch : zones[g].metrics.patches) {
      if (std::find(names.begin(), names.end(), patch.name) == names.end()) continue;
      for (mesh::Index node : patch.nodes) {
        mesh::Vec3 x = zones[g].zone.coordinates[node];
        if (!s.coordinates.empty()) {
          x = {s.coordinates[node][0], s.coordinates[node][1], s.coordinates[node][2]};
        }
        const double p = s.pressure[node];
        out += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{}\n", x.x, x.y, x.z, p,
                           (p - r.freestream_pressure) / r.dynamic_pressure, patch.name,
                           c.grids[g].name);
      }
    }
  }
  write_file_atomically(path, out);
}

void write_chimera_solution(const std::string& path, const dynamics::FlowCase& c,
                            const std::vector<mesh::PreparedZone>& zones,
                            const std::vector<dynamics::SolutionSnapshot>& solutions) {
  mesh::Mesh m;
  m.source = c.source;
  std::vector<mesh::ZoneSolution> fields;
  for (std::size_t g = 0; g < zones.size(); ++g) {
    mesh::Zone z = zones[g].zone;
    z.name = c.grids[g].name;
    const auto& s = solutions[g];
    if (!s.coordinates.empty()) {
      for (std::size_t i = 0; i < z.coordinates.size(); ++i) {
        z.coordinates[i] = {s.coordinates[i][0], s.coordinates[i][1], s.coordinates[i][2]};
      }
    }
    m.zones.push_back(std::move(z));
    fields.push_back(fields_of(s));
  }
  mesh::write_cgns(path, m, fields);
}

}  // namespace redyn::apps
