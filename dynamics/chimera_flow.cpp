#include "dynamics/chimera_flow.hpp"

#include <algorithm>

namespace redyn::dynamics {

std::size_t grid_index(const FlowCase& c, const std::string& name, const std::string& where) {
  for (std::size_t g = 0; g < c.grids.size(); ++g) {
    if (c.grids[g].name == name) return g;
  }
  std::string names;
  for (const GridSettings& g : c.grids) names += (names.empty() ? "" : ", ") + g.name;
  throw std::runtime_error(
      fmt::format("{}: {}: no grid '{}' (grids: {})", c.source, where, name, names));
}

FlowCase grid_case(const FlowCase& c, std::size_t grid) {
  const GridSettings& g = c.grids.at(grid);
  FlowCase out = c;
  out.grids.clear();
  out.chimera = {};
  out.mesh = g.mesh;
  out.grid_name = g.name;
  out.boundaries = g.boundaries;
  out.boundaries_key = "grids." + g.name + ".boundaries";
  const auto couple = [&](const std::string& patch, BoundarySettings::Kind kind,
                          const std::string& where) {
    if (g.boundaries.count(patch)) {
      throw std::runtime_error(fmt::format(
          "{}: grids.{}.boundaries.{}: the patch is coupled by {}; remove its condition", c.source,
          g.name, patch, where));
    }
    BoundarySettings b;
    b.kind = kind;
    out.boundaries[patch] = b;
  };
  for (const InterfaceSettings& i : c.chimera.interfaces) {
    const auto kind = i.coupling == InterfaceSettings::Coupling::Conservative
                          ? BoundarySettings::Kind::ChimeraFlux
                          : BoundarySettings::Kind::ChimeraExtrapolation;
    if (i.grid_a == g.name) couple(i.patch_a, kind, "chimera.interfaces." + i.name);
    if (i.grid_b == g.name) couple(i.patch_b, kind, "chimera.interfaces." + i.name);
  }
  if (c.chimera.overset.enabled) {
    // Outer-fringe nodes are interpolated; their boundary flux only has to be harmless.
    for (const OversetGridEntry& e : c.chimera.overset.grids) {
      if (e.grid != g.name) continue;
      for (const std::string& patch : e.outer) {
        couple(patch, BoundarySettings::Kind::ChimeraExtrapolation,
               "chimera.overset (outer fringe)");
      }
    }
  }
  // Load patches: those of this grid; none if the case names only other grids' patches.
  if (!c.loads.patches.empty()) {
    out.loads.patches.clear();
    for (const std::string& p : c.loads.patches) {
      if (g.boundaries.count(p)) out.loads.patches.push_back(p);
    }
    out.loads.none = out.loads.patches.empty();
  }
  return out;
}

}  // namespace redyn::dynamics
