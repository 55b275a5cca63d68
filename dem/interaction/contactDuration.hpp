#pragma once
// Closed forms of the linear spring-dashpot collision (Eq. 8) between two free
// particles of reduced mass m_r = m_i m_j / (m_i + m_j) (Luding 1998):
//   omega_0^2 = k_n / m_r,  eta = gamma_n / (2 m_r),  omega = sqrt(omega_0^2 - eta^2),
//   t_c = pi / omega,       e_n = exp(-eta t_c).
// The default time step is t_c/50; a step above t_c/10 cannot resolve a contact.
#include <string>

namespace wetgran::dem {

double contactDuration(double normalStiffness, double normalDamping, double reducedMass);
double normalRestitution(double normalStiffness, double normalDamping, double reducedMass);

// t_c / 50 when `requested` is 0, else `requested` after checking it against t_c / 10.
// Throws std::invalid_argument with a message naming both numbers otherwise.
double chooseTimeStep(double requested, double normalStiffness, double normalDamping,
                      double particleMass);

}  // namespace wetgran::dem
