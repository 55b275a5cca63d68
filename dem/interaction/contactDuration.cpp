#include "dem/interaction/contactDuration.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wetgran::dem {

namespace {
double dampedFrequency(double k, double gamma, double reducedMass) {
  const double w0sq = k / reducedMass;
  const double eta = gamma / (2.0 * reducedMass);
  const double wsq = w0sq - eta * eta;
  if (!(k > 0.0) || !(reducedMass > 0.0) || !(wsq > 0.0)) {
    std::ostringstream msg;
    msg << "contact law: normal stiffness " << k << " N/m and damping " << gamma
        << " kg/s with reduced mass " << reducedMass
        << " kg give an overdamped or invalid contact (need k_n > 0 and gamma_n^2 < 4 k_n m_r)";
    throw std::invalid_argument(msg.str());
  }
  return std::sqrt(wsq);
}
}  // namespace

double contactDuration(double k, double gamma, double reducedMass) {
  return M_PI / dampedFrequency(k, gamma, reducedMass);
}

double normalRestitution(double k, double gamma, double reducedMass) {
  const double eta = gamma / (2.0 * reducedMass);
  return std::exp(-eta * contactDuration(k, gamma, reducedMass));
}

double chooseTimeStep(double requested, double k, double gamma, double particleMass) {
  const double tc = contactDuration(k, gamma, 0.5 * particleMass);
  if (requested == 0.0) return tc / 50.0;
  if (!(requested > 0.0) || requested > tc / 10.0) {
    std::ostringstream msg;
    msg << "time step " << requested << " s is not allowed: it must be > 0 and at most t_c/10 = "
        << tc / 10.0 << " s, where t_c = " << tc
        << " s is the contact duration of two free particles (k_n = " << k
        << " N/m, gamma_n = " << gamma << " kg/s, m = " << particleMass
        << " kg); a larger step cannot resolve a collision. Use 0 for the default t_c/50 = "
        << tc / 50.0 << " s";
    throw std::invalid_argument(msg.str());
  }
  return requested;
}

}  // namespace wetgran::dem
