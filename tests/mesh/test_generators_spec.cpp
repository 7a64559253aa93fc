// Generator specs: parsing, canonical text, accepted specs and their meshes, rejected specs and
// the messages naming the parameter and the allowed values, describe_generators().
#include "mesh/generators/generator_spec.hpp"
#include "mesh/mesh_error.hpp"
#include "test_generators_checks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace redyn::mesh;
using namespace redyn::mesh::test_generators;

TEST_CASE("parse_generator_spec: syntax, nesting, whitespace, canonical text", "[generators]") {
  const GeneratorSpec bare = parse_generator_spec("cylinder");
  CHECK(bare.name == "cylinder");
  CHECK(bare.parameters.empty());
  CHECK(parse_generator_spec("  cylinder ( ) ") == bare);

  const GeneratorSpec naca = parse_generator_spec("naca(digits=0012,level=coarse)");
  CHECK(naca.name == "naca");
  CHECK(naca.parameters ==
        std::map<std::string, std::string>{{"digits", "0012"}, {"level", "coarse"}});
  CHECK(parse_generator_spec(" naca ( level = coarse , digits = 0012 ) ") == naca);
  CHECK(to_string(naca) == "naca(digits=0012,level=coarse)");

  const GeneratorSpec rev = parse_generator_spec("revolve(of=capsule( half = true ),segments=32)");
  CHECK(rev.name == "revolve");
  CHECK(rev.parameters.at("of") == "capsule(half=true)");
  CHECK(rev.parameters.at("segments") == "32");
  CHECK(parse_generator_spec(to_string(rev)) == rev);
  const GeneratorSpec deep =
      parse_generator_spec("extrude(of=revolve(of=rectangle(y0=0,nx=2),segments=4),nz=2)");
  CHECK(deep.parameters.at("of") == "revolve(of=rectangle(nx=2,y0=0),segments=4)");

  // A file name parses as a bare name that is no generator (the command line's fallback).
  CHECK(parse_generator_spec("meshes/wing.su2").name == "meshes/wing.su2");
  CHECK_FALSE(is_generator_name("meshes/wing.su2"));
  for (const char* name : {"naca", "cylinder", "capsule", "capsule3d", "ramp", "rectangle", "box",
                           "extrude", "revolve"}) {
    CHECK(is_generator_name(name));
  }

  const std::vector<std::pair<const char*, const char*>> malformed{
      {"", "expected a generator name"},
      {"box(nx=4", "missing ')'"},
      {"box(nx=4,,ny=3)", "expected a parameter name"},
      {"box(nx=4,nx=5)", "parameter 'nx' repeated"},
      {"box(nx)", "expected '=' after parameter 'nx'"},
      {"box(nx=)", "expected a value for parameter 'nx'"},
      {"box(nx=4) extra", "unexpected 'extra'"},
      {"box(nx=4 5)", "expected ',' or ')'"},
      {"box(n-x=4)", "parameter name 'n-x'"},
      {"revolve(of=capsule(half=true)", "missing ')'"},
  };
  for (const auto& [text, message] : malformed) {
    INFO("spec '" << text << "'");
    try {
      parse_generator_spec(text);
      FAIL("accepted");
    } catch (const MeshError& e) {
      CHECK_THAT(e.what(), Catch::Contains(message));
      CHECK_THAT(e.what(), Catch::Contains("column"));
    }
  }
}

TEST_CASE("generate_mesh: accepted specs", "[generators]") {
  struct Accepted {
    const char* text;
    int dimension;
    Index nodes;
    Index elements;
  };
  // Counts derived from the parameters (see the generator tests for the formulas).
  const std::vector<Accepted> table{
      {"naca(digits=0012,level=coarse)", 2, 144 * 37, 144 * 12 + 2 * 144 * 24},
      {"naca", 2, 144 * 37, 144 * 12 + 2 * 144 * 24},
      {"naca(digits=2412,surface_cells=64,normal_cells=10,quad_layers=4)", 2, 64 * 11,
       64 * 4 + 2 * 64 * 6},
      {"cylinder", 2, 128 * 33, 128 * 12 + 2 * 128 * 20},
      {"cylinder(half=true,radius=2,farfield_radius=50)", 2, 65 * 33, 64 * 12 + 2 * 64 * 20},
      {"cylinder(forebody=true,radius=2,farfield_radius=50)", 2, 65 * 33, 64 * 12 + 2 * 64 * 20},
      {"capsule", 2, 160 * 41, 160 * 16 + 2 * 160 * 24},
      {"capsule(half=true,diameter=4.4)", 2, 81 * 41, 80 * 16 + 2 * 80 * 24},
      {"capsule(back_radius=0,cone_half_angle=15)", 2, 160 * 41, 160 * 16 + 2 * 160 * 24},
      {"ramp", 2, 97 * 49, 96 * 48},
      {"ramp(angle=15,type=tri,nx=10,ny=5)", 2, 11 * 6, 2 * 50},
      {"rectangle( nx = 3 , ny = 2 )", 2, 12, 6},
      {"rectangle(type=mixed,nx=3,ny=3)", 2, 16, 5 + 2 * 4},
      {"box", 3, 9 * 9 * 9, 512},
      {"box(type=mixed,nx=8)", 3, 9 * 9 * 9, 2 * 64 + 64 * (1 + 4) + 2 * 6 * 64 + 3 * 2 * 64},
      {"box(type=pyramid,nx=2,ny=2,nz=2)", 3, 27 + 8, 48},
      {"extrude(of=rectangle(nx=2,ny=2,type=tri),nz=3)", 3, 9 * 4, 8 * 3},
      {"extrude(of=ramp(nx=4,ny=2),z_patches=symmetry)", 3, 15 * 5, 8 * 4},
      {"revolve(of=rectangle(nx=2,ny=2),segments=8)", 3, 3 + 6 * 8, 8 * 4},
      {"revolve(of=rectangle(nx=2,ny=2),segments=2,sector_deg=90)", 3, 3 + 6 * 3, 2 * 4},
      {"capsule3d(segments=4)", 3, 2 * 41 + 79 * 41 * 4, 4 * (80 * 16 + 2 * 80 * 24)},
  };
  for (const auto& a : table) {
    INFO("spec '" << a.text << "'");
    const Mesh mesh = generate_mesh(a.text);
    CHECK(mesh.source ==
          std::string(a.text).substr(0, std::string(a.text).find_last_not_of(' ') + 1));
    REQUIRE(mesh.zones.size() == 1);
    const Zone& z = mesh.zones[0];
    CHECK(z.dimension == a.dimension);
    CHECK(z.node_count() == a.nodes);
    CHECK(z.element_count() == a.elements);
    CHECK(min_signed_measure(z) > 0.0);
  }
  const GeneratorSpec spec = parse_generator_spec("box( nz = 2 ,type=tet)");
  const Mesh mesh = generate_mesh(spec);
  CHECK(mesh.source == "box(nz=2,type=tet)");
  CHECK(conformity_problem(mesh.zones[0]).empty());
  const Mesh revolved = generate_mesh("revolve(of=capsule(half=true),segments=32)");
  CHECK(revolved.source == "revolve(of=capsule(half=true),segments=32)");
  CHECK(revolved.zones[0].dimension == 3);
  CHECK(revolved.zones[0].find_patch("axis") == nullptr);
}

TEST_CASE("generate_mesh: rejected specs name the parameter and what is allowed", "[generators]") {
  const std::vector<std::pair<const char*, std::vector<const char*>>> table{
      {"nosuch", {"unknown generator 'nosuch'", "naca, cylinder"}},
      {"box(nx=abc)", {"box: parameter 'nx'", "an integer in [1, 100000]", "got 'abc'"}},
      {"box(nx=0)", {"parameter 'nx'", "[1, 100000]", "got '0'"}},
      {"box(nx=2.5)", {"parameter 'nx'", "got '2.5'"}},
      {"box(color=red)", {"unknown parameter 'color'", "nx, ny, nz, type"}},
      {"box(type=cube)", {"parameter 'type'", "hex|prism|tet|pyramid|mixed", "got 'cube'"}},
      {"box(type=mixed,nz=2)", {"parameter 'nz'", ">= 3"}},
      {"box(x0=1,x1=0)", {"parameter 'x1'", "> x0"}},
      {"box(nx=100000,ny=100000,nz=10)", {"parameter 'nx'", "cells"}},
      {"rectangle(type=hex)", {"parameter 'type'", "quad|tri|mixed"}},
      {"rectangle(x1=nan)", {"parameter 'x1'"}},
      {"naca(digits=12345)", {"naca: parameter 'digits'", "4 digits MPTT", "got '12345'"}},
      {"naca(digits=0000)", {"parameter 'digits'", "TT >= 01"}},
      {"naca(digits=2012)", {"parameter 'digits'"}},
      {"naca(digits=00a2)", {"parameter 'digits'"}},
      {"naca(level=ultra)", {"parameter 'level'", "coarse|medium|fine"}},
      {"naca(surface_cells=101)", {"parameter 'surface_cells'", "even"}},
      {"naca(quad_layers=100)", {"parameter 'quad_layers'", "normal_cells = 36"}},
      {"naca(farfield_radius=-3)", {"parameter 'farfield_radius'", "> 0"}},
      {"naca(growth_ratio=5)", {"parameter 'growth_ratio'", "[1, 3]"}},
      {"cylinder(half=maybe)", {"parameter 'half'", "true|false"}},
      {"cylinder(half=true,forebody=true)", {"parameter 'forebody'", "false with half=true"}},
      {"cylinder(radius=0)", {"parameter 'radius'", "> 0"}},
      {"capsule(nose_radius=0.5)", {"nose_radius must exceed diameter/2"}},
      {"capsule(length=0.3)", {"length is too short"}},
      {"capsule(cone_half_angle=75)", {"parameter 'cone_half_angle'", "[0, 60] deg"}},
      {"ramp(length=-1)", {"parameter 'length'", "> 0 m"}},
      {"ramp(angle=60)", {"reaches the top of the channel"}},
      {"extrude(nz=2)", {"extrude: parameter 'of'", "missing"}},
      {"extrude(of=box)", {"parameter 'of'", "2-D generator"}},
      {"extrude(of=nosuch(a=1))", {"parameter 'of'"}},
      {"extrude(of=rectangle(nx=0))", {"rectangle: parameter 'nx'"}},
      {"revolve(of=naca)", {"parameter 'of'", "half-section"}},
      {"revolve(of=rectangle,segments=2)", {"parameter 'segments'", ">= 3"}},
      {"revolve(of=rectangle,sector_deg=0)", {"parameter 'sector_deg'", "(0, 360]"}},
      {"revolve(of=rectangle,sector_deg=200,segments=1)", {"parameter 'segments'"}},
  };
  for (const auto& [text, fragments] : table) {
    INFO("spec '" << text << "'");
    try {
      generate_mesh(text);
      FAIL("accepted");
    } catch (const MeshError& e) {
      // The message starts with the spec text, so the command line can print it as is.
      CHECK_THAT(e.what(), Catch::StartsWith(std::string(text) + ": "));
      for (const char* fragment : fragments) {
        CHECK_THAT(e.what(), Catch::Contains(fragment));
      }
    }
  }
}

TEST_CASE("describe_generators: one line per generator with its parameters", "[generators]") {
  const std::string text = describe_generators();
  std::istringstream lines(text);
  std::string line;
  std::vector<std::string> all;
  while (std::getline(lines, line)) {
    all.push_back(line);
  }
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected{
      {"naca", {"digits=0012", "level=coarse {coarse|medium|fine}", "farfield_radius=30 chord"}},
      {"cylinder", {"radius=0.5 m", "half=false"}},
      {"capsule", {"diameter=2.2 m", "nose_radius=1.016*diameter", "cone_half_angle=7 deg"}},
      {"capsule3d", {"segments=32"}},
      {"ramp",
       {"angle=40 deg", "type=quad {quad|tri|mixed}", "Patches: inflow, outflow, wall",
        "x_begin=0 m", "x_end=length"}},
      {"rectangle", {"nx=10", "Patches: xmin, xmax, ymin, ymax"}},
      {"disc", {"radius=1 m", "surface_cells=64", "outer_rings=0", "Patches: farfield"}},
      {"annulus", {"inner_radius=0.5 m", "rings=8", "Patches: inner, outer"}},
      {"box", {"type=hex {hex|prism|tet|pyramid|mixed}"}},
      {"extrude", {"of=<2-D spec>", "nz=4", "z_patches=zmin_zmax {zmin_zmax|symmetry}"}},
      {"translate", {"of=<spec>", "dx=0", "dy=0", "dz=0"}},
      {"revolve", {"segments=32", "sector_deg=360 deg"}},
  };
  REQUIRE(all.size() == expected.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    INFO(all[i]);
    CHECK_THAT(all[i], Catch::StartsWith("  " + expected[i].first + "("));
    for (const auto& fragment : expected[i].second) {
      CHECK_THAT(all[i], Catch::Contains(fragment));
    }
  }
}

TEST_CASE("Chimera pieces: ramp column ranges, far-field centres, translation", "[generators]") {
  using redyn::mesh::generate_mesh;
  const auto full = generate_mesh("ramp(nx=40,ny=10,ramp_start=0.3,height=0.8)").zones[0];
  const auto left = generate_mesh("ramp(nx=40,ny=10,ramp_start=0.3,height=0.8,x_end=0.6)").zones[0];
  const auto right =
      generate_mesh("ramp(nx=40,ny=10,ramp_start=0.3,height=0.8,x_begin=0.6)").zones[0];
  // The two pieces share the column x = 0.6: their nodes add up to the full lattice's plus
  // one column, and their cells to the full lattice's.
  CHECK(left.node_count() + right.node_count() == full.node_count() + 11);
  CHECK(left.element_count() + right.element_count() == full.element_count());
  const auto names = [](const redyn::mesh::Zone& z) {
    std::vector<std::string> n;
    for (const auto& p : z.patches) n.push_back(p.name);
    return n;
  };
  const auto has = [&](const redyn::mesh::Zone& z, const std::string& name) {
    const auto n = names(z);
    return std::find(n.begin(), n.end(), name) != n.end();
  };
  CHECK(has(left, "interface"));
  CHECK(has(left, "inflow"));
  CHECK(has(right, "interface"));
  CHECK(has(right, "outflow"));
  CHECK_FALSE(has(full, "interface"));
  for (const auto& x : left.coordinates) CHECK(x.x <= 0.6 + 1e-12);
  for (const auto& x : right.coordinates) CHECK(x.x >= 0.6 - 1e-12);
  CHECK_THROWS_AS(generate_mesh("ramp(nx=40,ny=10,x_begin=0.5,x_end=0.5)"), MeshError);

  // The O-grid's far field centred where asked: every far-field node at the radius from it.
  const auto capsule =
      generate_mesh("capsule(diameter=1,farfield_radius=1.6,farfield_center_x=0.35)").zones[0];
  const auto shifted =
      generate_mesh("translate(of=cylinder(radius=1.6,farfield_radius=20),dx=0.35,dy=-0.25)")
          .zones[0];
  for (const auto& patch : capsule.patches) {
    if (patch.name != "farfield") continue;
    for (const auto node : patch.faces.nodes) {
      {
        const auto& x = capsule.coordinates[node];
        CHECK(std::hypot(x.x - 0.35, x.y) == Approx(1.6).epsilon(1e-12));
      }
    }
  }
  for (const auto& patch : shifted.patches) {
    if (patch.name != "wall") continue;
    for (const auto node : patch.faces.nodes) {
      {
        const auto& x = shifted.coordinates[node];
        CHECK(std::hypot(x.x - 0.35, x.y + 0.25) == Approx(1.6).epsilon(1e-12));
      }
    }
  }
  CHECK_THROWS_AS(generate_mesh("translate(of=rectangle,dz=1)"), MeshError);
}
