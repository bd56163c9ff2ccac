#pragma once
// Element-level kernels for one element of a Model, whatever its family: stiffness, mass,
// internal force, pressure and traction loads (each built on fem/element_family.hpp's
// with_element). Matrices have a fixed maximum size (81 = 27 nodes x 3 DOF), so the hot
// assembly loop allocates nothing.
#include <Eigen/Core>

#include "fem/materials/element_history.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

using ElementMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 81, 81>;
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 81, 1>;

// DOF per node that element e uses (6 shells, 3 bricks).
int element_dofs_per_node(const Model& model, int e);
void element_stiffness(const Model& model, int e, ElementMatrix& K);
// Material points of element e (their history lives at ElementHistory.view(0..points-1)).
int element_points(const Model& model, int e);
// History doubles per point of element e (the largest of its points' laws).
int element_history_size(const Model& model, int e);
// Internal force and consistent tangent of element e at element displacements ue (small
// strains; history updated in its trial copy).
void element_internal_force(const Model& model, int e, const ElementVector& ue,
                            const ElementHistory& history, ElementVector& f, ElementMatrix& K);
void element_mass(const Model& model, int e, ElementMatrix& M);
// Row-sum-free HRZ lumping of the consistent mass (Hinton, Rock & Zienkiewicz 1976): diagonal
// scaled so that each translation direction carries the element's total mass.
void element_lumped_mass(const Model& model, int e, ElementVector& m);
void element_pressure(const Model& model, const Face& face, double p, ElementVector& f);
void element_traction(const Model& model, const Face& face, const Vec3& q, ElementVector& f);

}  // namespace seiche::fem
