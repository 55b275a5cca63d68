#pragma once
// Normal contact force, linear spring-dashpot (paper Eq. 8):
//   f_n = k_n delta - gamma_n v_n,
// with the overlap delta (Eq. 7) and the normal relative speed v_n = (v_i - v_j).n_ij
// (n_ij pointing from j to i, so v_n > 0 while the particles separate). It acts only
// for delta > 0; the caller gates it (a select in the pair kernel, a branch at a wall).
// No cut-off of the tensile part that the dashpot gives at the end of a contact (as in
// the paper and in LIGGGHTS' hooke model), so the closed forms for t_c and e_n
// (contactDuration.hpp) hold exactly. Reach: none beyond touching.
//
// Called by the pair kernel, the planar walls and the contact records (one source, as
// LAMMPS' gran_sub_mod_kernel_defs.h): the arithmetic is the kernel's, bit for bit.
namespace wetgran::dem {

struct NormalSpringDashpotParameters {
  double stiffness = 110.0;  // k_n [N/m]
  double damping = 2.0e-3;   // gamma_n [kg/s]
};

// Magnitude along n (positive = repulsive) during a contact (delta > 0).
inline double normalSpringDashpotForce(double stiffness, double damping, double overlap,
                                       double normalSpeed) {
  return stiffness * overlap - damping * normalSpeed;
}

}  // namespace wetgran::dem
