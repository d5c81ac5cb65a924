#pragma once
// Wave loading of a FrameModel with water (rig.water) and Morison data on its legs
// (rig.legs[i].hydro): the linearised Morison load of morison.h on the wet part of every
// leg element (y <= d; the element that pierces the still water level is integrated
// over its wet part only), with sigma_U(y) from the JONSWAP spectrum at each Gauss point.
//
// Frequency domain (thesis eq. 2.29). With the elevation eta at x = 0 as the single
// input, the equivalent nodal force is F(w) = h(w) eta(w), with
//   h(w) = sum_elements sum_p W(:, p) m [i w^2 rho Cm Ae + w K_d(y_p)] c(y_p) exp(-i k x),
// (m the leg multiplicity, x = 0 for the windward leg and 42 m for the leeward legs), so
//   S_F(w) = h(w) S_eta(w) h(w)^H  (rank one), and the response S_y = H S_F H^H (eq. 2.27)
// with H from M, C + C_h, K.
//
// Time domain. The elevation eta(x, t) = sum_n a_n cos(w_n t - k_n x + phi_n) with
// a_n = sqrt(2 S(w_n) dw) and phases phi_n uniform on [0, 2 pi) from spud::Rng(seed);
// the nodal force is the same sum with each component through h(w_n). The frequencies
// are the harmonics w_n = n dw, dw = 2 pi / (steps dt), of the record inside the band,
// so the sum is evaluated exactly by one inverse FFT per DOF (the record is periodic
// over its own length, and never repeats inside it).
//
// Units: S_eta in m^2 s/rad, S_F in N^2 s/rad (one-sided in w); Welch PSDs (per Hz)
// compare as S_Hz = 2 pi S_w.
#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstdint>
#include <vector>

#include "core/analysis/response.h"
#include "core/hydro/jonswap.h"
#include "core/hydro/morison.h"
#include "core/model/damping.h"
#include "core/model/frame_model.h"

namespace spud::hydro {

struct WaveLoadingOptions {
  double omegaMin = 0.0;  // rad/s; 0: 0.5 wp (the JONSWAP density there is ~1e-9 of its peak)
  double omegaMax = 0.0;  // rad/s; 0: 6 wp (above it lies ~1e-4 of m0)
  int lines = 4000;       // frequency lines of the sigma_U quadrature over the band
  JonswapNormalisation normalisation = JonswapNormalisation::Exact;
  double gravity = 9.81;  // m/s^2
};

// The wet part of one leg element and its quadrature.
struct WetElement {
  int element = 0;           // index into model.elements()
  int leg = 0;
  int legElement = 0;        // 1-based position on the leg from the sea bed (K1..K10)
  double multiplicity = 1.0;
  double L = 0.0, phi = 0.0;  // length, axis angle
  double s0 = 0.0, s1 = 0.0;  // wet part along the axis
  double inertia = 0.0;       // rho Cm Ae per physical leg, kg/m
  double dragFactor = 0.0;    // 1/2 rho Cd De sqrt(8/pi) per physical leg, kg/m^3 (K_d = dragFactor sigma_U)
  ElementQuadrature quad;
  std::array<double, 5> x{}, y{}, sigmaU{}, Kd{};  // at the Gauss points (Kd per physical leg, N s/m^2)
  DofExpr dofs[6];            // u1, v1, theta1, u2, v2, theta2
  double wetLength() const { return s1 - s0; }
};

// One realisation of the sea and of its nodal forces.
struct WaveRecord {
  double dt = 0.0;
  Eigen::VectorXd omega, amplitude, phase;  // the components (rad/s, m, rad)
  Eigen::VectorXd eta;                      // elevation at x = 0, m (steps)
  Eigen::MatrixXd P;                        // nodal forces, n_dof x steps
};

class WaveLoading {
 public:
  // Throws InputError naming the field if the rig has no water or no leg has hydro data.
  WaveLoading(const FrameModel& model, const SeaState& sea, const WaveLoadingOptions& opt = {});

  const Jonswap& spectrum() const { return spectrum_; }
  double omegaMin() const { return wMin_; }
  double omegaMax() const { return wMax_; }
  double depth() const { return depth_; }
  double density() const { return rho_; }
  double gravity() const { return g_; }
  int dofCount() const { return ndof_; }
  const std::vector<WetElement>& wetElements() const { return wet_; }

  // Standard deviation of the horizontal wave particle velocity at height y over the band.
  double sigmaU(double y) const;
  // Variance of the band-limited elevation: int S_eta dw over the band (~Hs^2/16).
  double elevationVariance() const { return m0Band_; }

  // Hydrodynamic damping matrix C_h = sum of int N^T m K_d N over the wet parts.
  const Eigen::MatrixXd& hydrodynamicDamping() const { return Ch_; }
  // s with C replaced by C + C_h.
  StructuralMatrices withHydrodynamicDamping(StructuralMatrices s) const;

  // h(w): nodal force per unit elevation amplitude at x = 0 (n_dof).
  Eigen::VectorXcd forceTransfer(double omega) const;
  // S_F(w) = h S_eta h^H (eq. 2.29), N^2 s/rad; zero outside the band.
  Eigen::MatrixXcd forcePsd(double omega) const;

  // A realisation of `steps` samples at dt; throws Error if the band holds no harmonic
  // of the record or lies above the Nyquist frequency.
  WaveRecord simulate(double dt, Eigen::Index steps, std::uint64_t seed) const;

 private:
  Jonswap spectrum_;
  double wMin_ = 0, wMax_ = 0, depth_ = 0, rho_ = 0, g_ = 0, m0Band_ = 0;
  int ndof_ = 0;
  Eigen::VectorXd gridW_, gridS_, gridK_, gridWeight_;  // sigma_U quadrature
  std::vector<WetElement> wet_;
  Eigen::MatrixXd Ch_;
};

// Frequency-domain response to the waves: H_y(w) h(w) for the outputs (n_out), with
// H_y = (i w)^d S (-w^2 M + i w C + K)^-1 and s the total matrices (C including C_h).
Eigen::VectorXcd waveOutputTransfer(const FrameModel& model, const StructuralMatrices& s, const WaveLoading& w,
                                    const std::vector<OutputSpec>& outputs, double omega);

// Natural frequencies and damping ratios of M, C, K from the state-space eigenvalues
// lambda = -zeta w_n +- i w_n sqrt(1 - zeta^2) (non-classical C allowed), ascending w_n.
struct DampedModes {
  Eigen::VectorXd omegaN, zeta;
};
DampedModes dampedModes(const StructuralMatrices& s);

// One-mode estimate of the damping ratio that C_h adds to mode r (0-based) of the
// undamped model: phi_r^T C_h phi_r / (2 w_r), phi_r mass-normalised.
double oneModeDampingIncrease(const StructuralMatrices& s, const Eigen::MatrixXd& Ch, int mode);

}  // namespace spud::hydro
