#include "dem/interaction/pairForceKernel.hpp"

#include <cmath>

#include "dem/interaction/rollingResistance.hpp"
#include "dem/interaction/torsionResistance.hpp"
#include "dem/interaction/willettSimple.hpp"

namespace wetgran::dem {

PairLaw makePairLaw(const ContactParameters& c, const CapillaryParameters& cap, double dt) {
  PairLaw law;
  law.kn = c.normalStiffness;
  law.gn = c.normalDamping;
  law.kt = c.tangentialStiffness;
  law.gt = c.tangentialDamping;
  law.mu = c.frictionCoefficient;
  law.kr = c.rollingStiffness;
  law.mur = c.rollingFrictionCoefficient;
  law.ko = c.torsionStiffness;
  law.muo = c.torsionFrictionCoefficient;
  law.dt = dt;
  law.capillary = cap.law;
  if (cap.law != CapillaryLaw::none) {
    const double theta = cap.contactAngleDeg * M_PI / 180.0;
    law.contactAngleRad = theta;
    law.surfaceTension = cap.surfaceTension;
    law.cosTheta = std::cos(theta);
    law.bridgeVolume = cap.bridgeVolume;
    // Eq. 12: s_crit = R (1 + theta/2) [(V/R^3)^(1/3) + 0.1 (V/R^3)^(2/3)]
    //               = (1 + theta/2) [V^(1/3) + 0.1 V^(2/3) / R].
    const double v3 = std::cbrt(cap.bridgeVolume);
    law.sCritA = (1.0 + 0.5 * theta) * v3;
    law.sCritB = (1.0 + 0.5 * theta) * 0.1 * v3 * v3;
  }
  return law;
}

double capillaryForce(const PairLaw& law, double gap, double radius) {
  switch (law.capillary) {
    case CapillaryLaw::willettSimple:
      return willettSimple(gap, radius, law.surfaceTension, law.cosTheta, law.bridgeVolume);
    case CapillaryLaw::willettFull:
      return law.fullPerPair
                 ? willettFull(gap, radius, law.surfaceTension, law.bridgeVolume, law.contactAngleRad)
                 : willettFull(gap, radius, law.surfaceTension, law.bridgeVolume, law.full);
    default:
      return 0.0;
  }
}

namespace {

template <CapillaryLaw Law>
void pairBlock(const PairLaw& law, const PairKernelInput& in, std::size_t k0, std::size_t k1,
               PairBlockResult& out) {
  const Vec3* __restrict x = in.x;
  const Vec3* __restrict v = in.v;
  const Vec3* __restrict w = in.w;
  const double* __restrict rad = in.radius;
  const std::uint32_t* __restrict pi = in.first;
  const std::uint32_t* __restrict pj = in.second;
  const std::uint8_t* __restrict img = in.image;
  Vec3* __restrict chi = in.tangential;
  std::uint8_t* __restrict bridge = in.bridge;
  const double* cosA = in.images->cosA;
  const double* sinA = in.images->sinA;
  const double* shX = in.images->shiftX;
  const double kn = law.kn, gn = law.gn, kt = law.kt, gt = law.gt, mu = law.mu, dt = law.dt;
  const double invKt = kt > 0.0 ? 1.0 / kt : 0.0;
  const double sigma = law.surfaceTension, cosT = law.cosTheta, vb = law.bridgeVolume;
  const double invVb = vb > 0.0 ? 1.0 / vb : 0.0;
  const double sA = law.sCritA, sB = law.sCritB;
  const std::size_t m = k1 - k0;

#pragma omp simd
  for (std::size_t q = 0; q < m; ++q) {
    const std::size_t k = k0 + q;
    const std::uint32_t i = pi[k], j = pj[k];
    const int c = img[k];
    const double ca = cosA[c], sa = sinA[c];
    // j's image in i's frame.
    const double xjx = ca * x[j].x() - sa * x[j].y() + shX[c];
    const double xjy = sa * x[j].x() + ca * x[j].y();
    const double xjz = x[j].z();
    const double vjx = ca * v[j].x() - sa * v[j].y(), vjy = sa * v[j].x() + ca * v[j].y(),
                 vjz = v[j].z();
    const double wjx = ca * w[j].x() - sa * w[j].y(), wjy = sa * w[j].x() + ca * w[j].y(),
                 wjz = w[j].z();
    const double dx = x[i].x() - xjx, dy = x[i].y() - xjy, dz = x[i].z() - xjz;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double invR = 1.0 / r;
    const double nx = dx * invR, ny = dy * invR, nz = dz * invR;
    const double ri = rad[i], rj = rad[j];
    const double delta = ri + rj - r;  // Eq. 7
    const bool contact = delta > 0.0;
    const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
    // Relative velocity of i's contact point with respect to j's.
    const double sx = ai * w[i].x() + aj * wjx, sy = ai * w[i].y() + aj * wjy,
                 sz = ai * w[i].z() + aj * wjz;
    const double vrx = v[i].x() - vjx - (sy * nz - sz * ny);
    const double vry = v[i].y() - vjy - (sz * nx - sx * nz);
    const double vrz = v[i].z() - vjz - (sx * ny - sy * nx);
    const double vn = vrx * nx + vry * ny + vrz * nz;
    const double vtx = vrx - vn * nx, vty = vry - vn * ny, vtz = vrz - vn * nz;
    // Eq. 8 (vn > 0 = separating, so the dashpot term is -gamma_n vn).
    const double fn = contact ? kn * delta - gn * vn : 0.0;
    // Eq. 9: spring turned into the tangent plane (length kept), then integrated.
    double cx = chi[k].x(), cy = chi[k].y(), cz = chi[k].z();
    const double before = cx * cx + cy * cy + cz * cz;
    const double cn = cx * nx + cy * ny + cz * nz;
    cx -= cn * nx;
    cy -= cn * ny;
    cz -= cn * nz;
    const double after = cx * cx + cy * cy + cz * cz;
    const double keep = after > 0.0 ? std::sqrt(before / after) : 0.0;
    cx = cx * keep + vtx * dt;
    cy = cy * keep + vty * dt;
    cz = cz * keep + vtz * dt;
    double ftx = -kt * cx - gt * vtx, fty = -kt * cy - gt * vty, ftz = -kt * cz - gt * vtz;
    // Eq. 10: Coulomb limit on the mechanical normal force.
    const double limit = mu * (fn > 0.0 ? fn : 0.0);
    const double ftsq = ftx * ftx + fty * fty + ftz * ftz;
    const bool slide = ftsq > limit * limit;
    const double scale = slide ? limit / std::sqrt(ftsq) : 1.0;
    ftx *= scale;
    fty *= scale;
    ftz *= scale;
    cx = slide ? -(ftx + gt * vtx) * invKt : cx;
    cy = slide ? -(fty + gt * vty) * invKt : cy;
    cz = slide ? -(ftz + gt * vtz) * invKt : cz;
    ftx = contact ? ftx : 0.0;
    fty = contact ? fty : 0.0;
    ftz = contact ? ftz : 0.0;
    chi[k] = Vec3(contact ? cx : 0.0, contact ? cy : 0.0, contact ? cz : 0.0);
    // Eq. 11-12: bridge formed at contact, kept while s <= s_crit.
    double fc = 0.0;
    if constexpr (Law != CapillaryLaw::none) {
      const double rb = 2.0 * ri * rj / (ri + rj);
      const double s = -delta;
      const bool intact = delta >= 0.0 || (bridge[k] != 0 && s <= sA + sB / rb);
      bridge[k] = intact ? 1 : 0;
      const double sp = s > 0.0 ? s : 0.0;
      if constexpr (Law == CapillaryLaw::willettSimple) {
        const double sh = sp * std::sqrt(rb * invVb);
        fc = intact ? 2.0 * M_PI * sigma * rb * cosT / (1.0 + 1.05 * sh + 2.5 * sh * sh) : 0.0;
      } else {
        fc = intact ? capillaryForce(law, s, rb) : 0.0;
      }
    }
    const double fnet = fn - fc;  // capillary attraction acts along -n on i
    out.fx[q] = fnet * nx + ftx;
    out.fy[q] = fnet * ny + fty;
    out.fz[q] = fnet * nz + ftz;
    // Torques l x f_t with l_i = -a_i n, l_j = +a_j n and f_j = -f_t.
    const double nfx = ny * ftz - nz * fty, nfy = nz * ftx - nx * ftz, nfz = nx * fty - ny * ftx;
    out.tix[q] = -ai * nfx;
    out.tiy[q] = -ai * nfy;
    out.tiz[q] = -ai * nfz;
    out.tjx[q] = -aj * nfx;
    out.tjy[q] = -aj * nfy;
    out.tjz[q] = -aj * nfz;
  }

  // Rolling and torsion resistance: off by default, scalar pass when on.
  if (in.rolling || in.torsion) {
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t k = k0 + q;
      const std::uint32_t i = pi[k], j = pj[k];
      const int c = img[k];
      const Vec3 d = x[i] - in.images->position(x[j], c);
      const double r = d.norm();
      const double delta = rad[i] + rad[j] - r;
      const Vec3 n = d / r;
      const Vec3 wrel = w[i] - in.images->vector(w[j], c);
      const double reff = rad[i] * rad[j] / (rad[i] + rad[j]);
      const double vn = (v[i] - in.images->vector(v[j], c)).dot(n);
      const double fn = delta > 0.0 ? law.kn * delta - law.gn * vn : 0.0;
      Vec3 t = Vec3::Zero();
      if (in.rolling) {
        if (delta > 0.0)
          t += rollingTorque(in.rolling[k], n, wrel, reff, law.dt, fn, law.kr, law.mur);
        else
          in.rolling[k].setZero();
      }
      if (in.torsion) {
        if (delta > 0.0)
          t += torsionTorque(in.torsion[k], n, wrel, reff, law.dt, fn, law.ko, law.muo);
        else
          in.torsion[k].setZero();
      }
      out.tix[q] += t.x();
      out.tiy[q] += t.y();
      out.tiz[q] += t.z();
      out.tjx[q] -= t.x();
      out.tjy[q] -= t.y();
      out.tjz[q] -= t.z();
    }
  }
}

}  // namespace

void computePairBlock(const PairLaw& law, const PairKernelInput& in, std::size_t k0,
                      std::size_t k1, PairBlockResult& out) {
  switch (law.capillary) {
    case CapillaryLaw::none:
      pairBlock<CapillaryLaw::none>(law, in, k0, k1, out);
      break;
    case CapillaryLaw::willettSimple:
      pairBlock<CapillaryLaw::willettSimple>(law, in, k0, k1, out);
      break;
    case CapillaryLaw::willettFull:
      pairBlock<CapillaryLaw::willettFull>(law, in, k0, k1, out);
      break;
  }
}

}  // namespace wetgran::dem
