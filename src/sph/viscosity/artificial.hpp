#pragma once
// Monaghan's artificial viscosity (Monaghan 1992, ARAA 30, eq. 4.1-4.2):
//   Pi_ab = (-alpha cbar_ab mu_ab + beta mu_ab^2) / rhobar_ab   when v_ab . r_ab < 0, else 0
//   mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2),  eta^2 = 0.01 h^2
// entering the momentum equation as  dv_a/dt -= sum_b m_b Pi_ab grad_a W_ab.
#include <algorithm>

namespace seiche::sph {

struct ArtificialViscosity {
  double alpha = 0.01;
  double beta = 0.0;

  // Pi_ab from mu_ab, the mean sound speed and the mean density.
  // Without a branch (the force pass's pair loop vectorises over it): mu_ab >= 0 gives 0.
  double pi(double mu, double c_mean, double rho_mean) const {
    const double approaching = std::min(mu, 0.0);
    return (-alpha * c_mean * approaching + beta * approaching * approaching) / rho_mean;
  }
};

}  // namespace seiche::sph
