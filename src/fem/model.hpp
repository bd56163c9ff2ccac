#pragma once
// The structural model as plain data: mesh, materials, element options, supports and loads
// (built from the case file by fem/case_builder.cpp or directly in tests).
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "fem/materials/material.hpp"
#include "fem/mesh.hpp"

namespace seiche::fem {

// Piecewise-linear factor of time; empty = 1 at all times; constant beyond the ends.
struct TimeFunction {
  std::vector<double> t, f;
  double operator()(double time) const;
};

enum class Dof : int { ux = 0, uy, uz, rx, ry, rz };

// Prescribed values (zero: fixed) on some DOFs of a node set; value(t) = value * history(t).
struct Support {
  std::vector<int> nodes;
  std::array<bool, 6> dofs{};
  std::array<double, 6> value{};
  TimeFunction history;
  std::string name;
};

struct NodalLoad {
  std::vector<int> nodes;
  Vec3 force = Vec3::Zero();   // per node [N]
  Vec3 moment = Vec3::Zero();  // per node [N m]
  TimeFunction history;
};

struct PressureLoad {
  std::vector<Face> faces;
  double pressure = 0.0;  // [Pa], pushing into the face
  TimeFunction history;
};

// Still-water pressure p(z) = density gravity (level - z) below `level`, 0 above, pushing into the
// faces (shells: along -n of the top or bottom face named; bricks: into the brick); gravity acts
// along -z. A dead load on the reference geometry (fem/hydrostatic_load.hpp, theory §17).
struct HydrostaticLoad {
  std::vector<Face> faces;
  double level = 0.0;       // still-water level z_s [m]
  double density = 1000.0;  // [kg/m^3]
  double gravity = 9.81;    // [m/s^2]
  TimeFunction history;
};

// Westergaard's added mass on a wet face set (fem/added_mass.hpp, theory-fem.md §18): the
// hydrodynamic pressure of an incompressible reservoir on a rigid vertical face, as a mass
// m_a(z) = 7/8 density sqrt(H (level - z)) per unit area for bottom <= z < level, 0 elsewhere,
// H = level - bottom, lumped on the face nodes' translations along the face normal (n n^T).
struct AddedMass {
  std::vector<Face> faces;
  std::string name;         // the face set, for the log and messages
  double level = 0.0;       // water level z_w [m]
  double bottom = 0.0;      // reservoir bottom [m]
  double density = 1000.0;  // [kg/m^3]
};

struct TractionLoad {
  std::vector<Face> faces;
  Vec3 traction = Vec3::Zero();  // [Pa] force per area, global axes
  TimeFunction history;
};

// Body force density rho * acceleration on all elements (self weight: acceleration = g).
struct BodyLoad {
  Vec3 acceleration = Vec3::Zero();
  TimeFunction history;
};

// A ground-motion component (base excitation in relative coordinates, docs/architecture.md): the
// structure is loaded by -M iota a_g(t), iota = `direction` on every translational DOF.
struct GroundMotion {
  Vec3 direction = Vec3::UnitX();  // unit vector
  TimeFunction acceleration;       // a_g(t) [m/s^2]; 0 before and after the record
  std::string name;                // the record, for messages
};

struct ElementOptions {
  int shell_thickness_points = 2;  // Gauss points through the thickness
  double drill_factor = 1.0e-3;    // k_d = drill_factor * G * h
  bool assumed_strain = true;      // false: plain Ahmad shell (baseline; locks)
  int brick_order = 3;             // 3: full, 2: reduced integration
  // Shell pressure loads act on the deformed surface (nonlinear analyses with corotational
  // kinematics; Assembler::add_follower_pressure) instead of the reference one.
  bool follower_pressure = false;
};

// A layered shell section (reinforced concrete, Hinton & Owen 1984 ch. 9): `layers` equal layers
// of the matrix material through the element's thickness (midpoint rule), plus smeared bar
// layers at z [m] from the mid-surface with area per unit width [m^2/m] (the equivalent layer
// thickness), each with its own uniaxial law (its bar angle set by the section). Theory §14.5.
struct LayeredSection {
  struct Bar {
    double z = 0.0;     // position from the mid-surface, along the director [m]
    double area = 0.0;  // bar area per unit width [m^2/m]
    Material law;       // rebar law with this layer's angle
  };
  std::string name;
  int matrix = 0;   // index into Model::materials
  int layers = 10;  // matrix layers
  std::vector<Bar> bars;
};

struct Model {
  Mesh mesh;
  std::vector<Material> materials;
  std::vector<std::string> material_names;
  ElementOptions options;
  std::vector<Support> supports;
  std::vector<NodalLoad> nodal_loads;
  std::vector<PressureLoad> pressure_loads;
  std::vector<TractionLoad> traction_loads;
  std::vector<HydrostaticLoad> hydrostatic_loads;
  std::vector<BodyLoad> body_loads;
  std::vector<GroundMotion> ground_motions;
  std::vector<AddedMass> added_masses;  // in the inertia of the dynamic analyses, not in K or f
  std::vector<LayeredSection> sections;
  std::vector<int> element_section;  // per element: index into sections, -1 (or empty): none
  // The layered section of shell element e, or nullptr for a homogeneous one.
  const LayeredSection* section_of(int e) const {
    const auto i = static_cast<std::size_t>(e);
    return i < element_section.size() && element_section[i] >= 0
               ? &sections[static_cast<std::size_t>(element_section[i])]
               : nullptr;
  }
};

// Support DOF masks by name: fixed, pinned, symmetry_x/y/z (normal translation and the two
// in-plane rotations), free.
std::array<bool, 6> support_mask(const std::string& type);
std::vector<std::string> support_types();

}  // namespace seiche::fem
