#pragma once
// JONSWAP wave spectrum (thesis eq. 2.10), one-sided in circular frequency:
//   S(w) = A (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4) gamma^r,
//   r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 (w <= wp) / 0.09 (w > wp),
// wp = 2 pi / Tp. Without the peak enhancement (gamma = 1, A = 1) this is the
// Pierson-Moskowitz spectrum, whose zeroth moment is exactly Hs^2/16. A normalises the
// enhanced spectrum back to m0 = Hs^2/16: either exactly (numerical quadrature of the
// peak factor, the default) or by Goda's fit A = 1 - 0.287 ln(gamma) (DNV-RP-C205
// sec. 3.5.5), which is within ~1% of exact for 1 <= gamma <= 7 (measured in
// tests/core/hydro/jonswap_test.cpp).
#include <string>

namespace spud::hydro {

struct SeaState {
  std::string name;
  double Hs = 0.0;     // significant wave height, m
  double Tp = 0.0;     // peak period, s
  double gamma = 1.0;  // peak enhancement factor
  double sigmaLow = 0.07, sigmaHigh = 0.09;  // spectral width parameters
  double omegaPeak() const;  // 2 pi / Tp, rad/s
};

// The two North Sea design sea states of thesis chapter 2 (Magellan at Franklin / Elgin).
SeaState franklinSea();  // Hs 7.59 m, Tp 11.13 s, gamma 4.7
SeaState elginSea();     // Hs 7.44 m, Tp 11.13 s, gamma 6.24
// "franklin" or "elgin"; throws spud::InputError naming `field` otherwise.
SeaState seaStateByName(const std::string& name, const std::string& field = "--sea");

// Throws spud::InputError naming the field ("sea.Hs") for a sea state the spectrum cannot use.
void validateSeaState(const SeaState& s);

enum class JonswapNormalisation { Exact, Goda };

class Jonswap {
 public:
  explicit Jonswap(const SeaState& sea, JonswapNormalisation norm = JonswapNormalisation::Exact);
  // Spectral density of the surface elevation, m^2 s/rad, at w rad/s (0 for w <= 0).
  double operator()(double omega) const;
  const SeaState& sea() const { return sea_; }
  double omegaPeak() const { return wp_; }
  double normalisation() const { return A_; }  // the factor A
  // Peak enhancement integral: m0 of the unnormalised (A = 1) spectrum / (Hs^2/16).
  double enhancementIntegral() const { return enhancement_; }

 private:
  SeaState sea_;
  double wp_ = 0.0, A_ = 1.0, enhancement_ = 1.0;
};

}  // namespace spud::hydro
