#pragma once
// Real FFTs through FFTW. Plans are cached per length and created under a lock
// (FFTW's planner is not thread-safe; executing a plan on new arrays is).
#include <Eigen/Core>
#include <complex>

namespace spud::dsp {

// One-sided spectrum X[k] = sum_n x[n] exp(-2 pi i k n / nfft), k = 0..nfft/2, of x
// zero-padded (or truncated: never; nfft >= x.size() is required) to nfft points.
// `portable`: see irfft.
Eigen::VectorXcd rfft(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index nfft, bool portable = false);
inline Eigen::VectorXcd rfft(const Eigen::Ref<const Eigen::VectorXd>& x) { return rfft(x, x.size()); }

// Inverse of rfft: x[n] = (1/nfft) sum_k X[k] exp(+2 pi i k n / nfft) over the full
// Hermitian spectrum; X has nfft/2+1 lines. Returns nfft samples. `portable` plans
// without SIMD kernels, for bit-identical results on every CPU (signal generation).
Eigen::VectorXd irfft(const Eigen::Ref<const Eigen::VectorXcd>& X, Eigen::Index nfft, bool portable = false);

// Frequencies (Hz) of the nfft/2+1 lines of a one-sided spectrum at sample rate fs.
Eigen::VectorXd rfftFrequencies(Eigen::Index nfft, double fs);

// Smallest n >= minimum of the form 2^a 3^b 5^c (fast FFTW lengths).
Eigen::Index fastFftLength(Eigen::Index minimum);

}  // namespace spud::dsp
