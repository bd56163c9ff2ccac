#pragma once
// Westergaard's added mass for structure-only seismic analyses (fem/model.hpp AddedMass,
// theory-fem.md §18). The hydrodynamic pressure of an incompressible reservoir of depth H on a
// rigid vertical face accelerated by a along its normal is, in Westergaard's parabolic
// approximation (Westergaard 1933, Trans. ASCE 98, eq. 36; Chopra 1967 for its accuracy),
//   p(z) = m_a(z) a,   m_a(z) = 7/8 rho sqrt(H (z_w - z))   (z_w = bottom + H, bottom <= z < z_w)
// per unit area of the wet face (0 above the water and below the bottom). As a mass it is
//   M_a = sum over faces of the n n^T blocks  m_i n_i n_i^T  on each face node's translations,
// lumped per face with the HRZ rule (Hinton, Rock & Zienkiewicz 1976): the node weights
// int N_i^2 m_a dA scaled so that they sum to the face's int m_a dA, the direction block
// int N_i^2 m_a n n^T dA scaled alike. Why HRZ and not the row sum int N_i m_a dA: the row sum
// of an 8-node (serendipity) face, a hex20 brick's or a shell8's, gives its corners negative
// masses (int N_corner dA = -A/12 on a flat face), which makes M indefinite; HRZ weights are
// positive on every element and keep the face's total exactly (its first moment, the height
// of the resultant, only to the mesh's resolution: the quadrature's is exact).
//
// Integration: order x order Gauss points on each face; a face or a piece of it that the water
// level touches (sqrt singularity of dm_a/dz at z_w) or the bottom crosses (a jump) is bisected
// (quadtree) up to max_depth, so that the error of the leaf next to the surface, a fixed
// fraction of that leaf's mass (~ h^1.5), falls by 2^-1.5 per bisection (added_mass.cpp).
//
// Limitations (theory-fem.md §18): incompressible water, a rigid dam, an infinitely long
// reservoir, a vertical face (an inclined face takes the same m_a(z) along its own normal, the
// usual engineering extension, not Westergaard's solution); m_a does not follow the
// deformation (reference geometry); no surface waves, no reservoir-bottom absorption, no
// radiation damping.
#include <vector>

#include "core/types.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

// The added mass of one node: a symmetric 3 x 3 block on its translations [kg].
struct NodalAddedMass {
  int node = 0;
  Mat3 block = Mat3::Zero();
};

// What the added mass of one face set amounts to, from its quadrature (not the lumped blocks).
struct AddedMassSummary {
  double mass = 0.0;                // int m_a dA [kg]
  double centroid = 0.0;            // int m_a z dA / int m_a dA [m] (0 when mass = 0)
  double wet_area = 0.0;            // area of the wet part [m^2]
  Vec3 normal_mass = Vec3::Zero();  // int m_a (n . e_d)^2 dA per axis d [kg]
};

// m_a(z) = 7/8 rho sqrt(H (z_w - z)) for bottom <= z < level, 0 elsewhere [kg/m^2]
// (Westergaard 1933, eq. 36).
double westergaard_mass_per_area(const AddedMass& added, double z);

// The quadrature totals of `added` over its faces.
AddedMassSummary summarize_added_mass(const Model& model, const DofMap& dofs,
                                      const AddedMass& added);

// The HRZ-lumped blocks of every added mass of the model, summed per node, in node order
// (nodes without added mass left out).
std::vector<NodalAddedMass> added_mass_blocks(const Model& model, const DofMap& dofs);

}  // namespace seiche::fem
