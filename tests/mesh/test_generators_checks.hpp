#pragma once
// Independent checks of generated zones for the generator tests: conformity (every interior face
// shared by exactly two elements with opposite orientation), boundary faces = patch faces,
// signed measures, patch measures, angles and exact equality of two zones.

#include "mesh/generators/element_measure.hpp"
#include "mesh/zone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace redyn::mesh::test_generators {

using FaceNodes = std::vector<Index>;

inline FaceNodes sorted(FaceNodes f) {
  std::sort(f.begin(), f.end());
  return f;
}

/// Whether `b` is `a` traversed the other way round (up to a cyclic shift).
inline bool is_reversed_cycle(const FaceNodes& a, const FaceNodes& b) {
  if (a.size() != b.size()) {
    return false;
  }
  FaceNodes r(b.rbegin(), b.rend());
  for (std::size_t shift = 0; shift < r.size(); ++shift) {
    if (std::equal(a.begin(), a.end(), r.begin())) {
      return true;
    }
    std::rotate(r.begin(), r.begin() + 1, r.end());
  }
  return false;
}

/// Whether `b` is `a` up to a cyclic shift, in either direction.
inline bool is_same_cycle(const FaceNodes& a, const FaceNodes& b) {
  if (a.size() != b.size()) {
    return false;
  }
  FaceNodes r = b;
  for (std::size_t shift = 0; shift < r.size(); ++shift) {
    if (std::equal(a.begin(), a.end(), r.begin())) {
      return true;
    }
    std::rotate(r.begin(), r.begin() + 1, r.end());
  }
  return is_reversed_cycle(a, b);
}

inline const std::set<std::string>& allowed_patch_names() {
  static const std::set<std::string> names{"wall", "farfield", "inflow", "outflow", "symmetry",
                                           "axis", "xmin",     "xmax",   "ymin",    "ymax",
                                           "zmin", "zmax",     "inner",  "outer"};
  return names;
}

/// Empty if `zone` is conforming and its patches cover exactly its boundary faces (each once,
/// each a face of an element); otherwise a description of the first problem found.
inline std::string conformity_problem(const Zone& zone) {
  struct Use {
    FaceNodes oriented;
    Index element;
  };
  std::map<FaceNodes, std::vector<Use>> faces;
  std::vector<char> referenced(zone.coordinates.size(), 0);
  for (Index e = 0; e < zone.element_count(); ++e) {
    const ElementType type = zone.elements.types[e];
    if (element_dimension(type) != zone.dimension) {
      return "element " + std::to_string(e) + " has the wrong dimension";
    }
    const auto nodes = zone.elements.element(e);
    for (Index v : nodes) {
      if (v < 0 || v >= zone.node_count()) {
        return "element " + std::to_string(e) + ": bad node";
      }
      referenced[v] = 1;
    }
    for (int f = 0; f < face_count(type); ++f) {
      const LocalFace& lf = local_face(type, f);
      FaceNodes oriented;
      for (int k = 0; k < lf.size; ++k) {
        oriented.push_back(nodes[lf.nodes[k]]);
      }
      faces[sorted(oriented)].push_back({oriented, e});
    }
  }
  for (std::size_t v = 0; v < referenced.size(); ++v) {
    if (!referenced[v]) {
      return "node " + std::to_string(v) + " is in no element";
    }
  }
  std::map<FaceNodes, int> boundary;  // sorted face -> times covered by patches
  for (const auto& [key, uses] : faces) {
    if (uses.size() > 2) {
      return "a face is shared by " + std::to_string(uses.size()) + " elements";
    }
    if (uses.size() == 2 && !is_reversed_cycle(uses[0].oriented, uses[1].oriented)) {
      return "elements " + std::to_string(uses[0].element) + " and " +
             std::to_string(uses[1].element) + " share a face with the same orientation";
    }
    if (uses.size() == 1) {
      boundary[key] = 0;
    }
  }
  std::set<std::string> names;
  for (const auto& patch : zone.patches) {
    if (!allowed_patch_names().count(patch.name)) {
      return "patch name '" + patch.name + "'";
    }
    if (!names.insert(patch.name).second) {
      return "patch '" + patch.name + "' twice";
    }
    if (patch.faces.empty()) {
      return "patch '" + patch.name + "' is empty";
    }
    for (Index f = 0; f < patch.faces.size(); ++f) {
      if (!is_boundary_face_type(patch.faces.types[f], zone.dimension)) {
        return "patch '" + patch.name + "' face " + std::to_string(f) + " has a wrong type";
      }
      const auto span = patch.faces.element(f);
      const FaceNodes face(span.begin(), span.end());
      const auto it = boundary.find(sorted(face));
      if (it == boundary.end()) {
        return "patch '" + patch.name + "' face " + std::to_string(f) + " is not a boundary face";
      }
      if (!is_same_cycle(faces[it->first][0].oriented, face)) {
        return "patch '" + patch.name + "' face " + std::to_string(f) +
               " has a node order that "
               "is no face of its element";
      }
      if (++it->second > 1) {
        return "patch '" + patch.name + "' face " + std::to_string(f) + " is covered twice";
      }
    }
  }
  for (const auto& [key, count] : boundary) {
    if (count == 0) {
      return "a boundary face is in no patch";
    }
  }
  return {};
}

inline double min_signed_measure(const Zone& zone) {
  double m = std::numeric_limits<double>::infinity();
  for (Index e = 0; e < zone.element_count(); ++e) {
    m = std::min(m, signed_measure(zone, e));
  }
  return m;
}

inline double total_measure(const Zone& zone) {
  double sum = 0.0;
  for (Index e = 0; e < zone.element_count(); ++e) {
    sum += signed_measure(zone, e);
  }
  return sum;
}

/// Length (2-D) or area (3-D) of the faces of patch `name` (0 if there is none).
inline double patch_measure(const Zone& zone, const std::string& name) {
  const BoundaryPatch* patch = zone.find_patch(name);
  if (patch == nullptr) {
    return 0.0;
  }
  double sum = 0.0;
  for (Index f = 0; f < patch->faces.size(); ++f) {
    const auto nodes = patch->faces.element(f);
    if (nodes.size() == 2) {
      sum += norm(zone.coordinates[nodes[1]] - zone.coordinates[nodes[0]]);
      continue;
    }
    Vec3 c;
    for (Index v : nodes) {
      c += zone.coordinates[v];
    }
    c *= 1.0 / nodes.size();
    Vec3 twice_area;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      twice_area += cross(zone.coordinates[nodes[k]] - c,
                          zone.coordinates[nodes[(k + 1) % nodes.size()]] - c);
    }
    sum += 0.5 * norm(twice_area);
  }
  return sum;
}

/// Smallest and largest interior angle [deg] over the elements of a 2-D zone.
inline std::pair<double, double> angle_range_2d(const Zone& zone) {
  double lo = 180.0;
  double hi = 0.0;
  for (Index e = 0; e < zone.element_count(); ++e) {
    const auto n = zone.elements.element(e);
    const std::size_t m = n.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3 u = zone.coordinates[n[(k + 1) % m]] - zone.coordinates[n[k]];
      const Vec3 v = zone.coordinates[n[(k + m - 1) % m]] - zone.coordinates[n[k]];
      const double angle = std::atan2(u.x * v.y - u.y * v.x, dot(u, v)) * 180.0 / std::numbers::pi;
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
  }
  return {lo, hi};
}

/// First moment of the area of a 2-D zone about the x-axis: the sum over elements of the
/// integral of y dA (polygon formula).
inline double first_moment_y(const Zone& zone) {
  double sum = 0.0;
  for (Index e = 0; e < zone.element_count(); ++e) {
    const auto n = zone.elements.element(e);
    for (std::size_t k = 0; k < n.size(); ++k) {
      const Vec3& a = zone.coordinates[n[k]];
      const Vec3& b = zone.coordinates[n[(k + 1) % n.size()]];
      sum += (a.y + b.y) * (a.x * b.y - b.x * a.y) / 6.0;
    }
  }
  return sum;
}

inline bool identical(const Zone& a, const Zone& b) {
  if (a.name != b.name || a.dimension != b.dimension || a.coordinates != b.coordinates ||
      a.elements.types != b.elements.types || a.elements.offsets != b.elements.offsets ||
      a.elements.nodes != b.elements.nodes || a.patches.size() != b.patches.size()) {
    return false;
  }
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    if (a.patches[p].name != b.patches[p].name ||
        a.patches[p].faces.types != b.patches[p].faces.types ||
        a.patches[p].faces.nodes != b.patches[p].faces.nodes) {
      return false;
    }
  }
  return true;
}

inline Index count_of(const Zone& zone, ElementType type) {
  return zone.elements.count_by_type()[static_cast<int>(type)];
}

}  // namespace redyn::mesh::test_generators
