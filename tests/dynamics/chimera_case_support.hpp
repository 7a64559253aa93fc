#pragma once
// A case file of cases/ with its grids loaded, for the tests that drive ChimeraFlow directly.

#include "apps/case_config.hpp"
#include "dynamics/flow_case.hpp"
#include "mesh/load_mesh.hpp"
#include "mesh/prepared_zone.hpp"

#include <string>
#include <utility>
#include <vector>

namespace redyn::dynamics::test {

/// A case and the prepared zones of its grids, in the case's order.
struct LoadedCase {
  FlowCase flow;
  std::vector<mesh::PreparedZone> zones;
};

/// cases/<name>.yaml (REDYN_SOURCE_DIR: the source tree) with its grids' meshes.
inline LoadedCase load_case(const std::string& name) {
  LoadedCase l;
  l.flow = apps::parse_case_file(std::string(REDYN_SOURCE_DIR) + "/cases/" + name + ".yaml");
  for (const auto& grid : l.flow.grids) {
    mesh::Mesh m = mesh::load_mesh(grid.mesh);
    l.zones.push_back(mesh::prepare_zone(std::move(m.zones[0]), m.source));
  }
  return l;
}

}  // namespace redyn::dynamics::test
