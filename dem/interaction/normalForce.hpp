#pragma once
// Normal contact force, linear spring-dashpot (paper Eq. 8):
//   f_n = k_n delta + gamma_n v_n,
// with the overlap delta (Eq. 7) and the approach speed v_n (positive while the
// particles move towards each other). It acts only for delta > 0; no cut-off of the
// tensile part that the dashpot gives at the end of a contact (as in the paper and in
// LIGGGHTS' hooke model), so the closed forms for t_c and e_n hold exactly.
namespace wetgran::dem {

// Magnitude along the normal (positive = repulsive). `approachSpeed` = -(v_i - v_j).n_ij
// with n_ij pointing from j to i.
inline double normalForce(double stiffness, double damping, double overlap, double approachSpeed) {
  return overlap > 0.0 ? stiffness * overlap + damping * approachSpeed : 0.0;
}

}  // namespace wetgran::dem
