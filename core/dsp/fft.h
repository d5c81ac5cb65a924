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

// One real transform length on its own SIMD-aligned buffers, for hot loops: FFTW's
// vector codelets need aligned arrays, which Eigen's vectors do not guarantee, so rfft and
// irfft plan for unaligned data (and FFTW copies through a buffer). Each workspace owns
// its buffers (one per thread); the plans are shared and executed with FFTW's new-array
// interface, which is thread-safe. Unnormalised both ways: backward(forward(x)) = n x.
// At 8192 and 16384 points the plans are FFTW_PATIENT ones from shipped wisdom (fft.cpp).
class RealFftWorkspace {
 public:
  explicit RealFftWorkspace(Eigen::Index n);
  ~RealFftWorkspace();
  RealFftWorkspace(const RealFftWorkspace&) = delete;
  RealFftWorkspace& operator=(const RealFftWorkspace&) = delete;

  Eigen::Index size() const { return n_; }
  Eigen::Map<Eigen::VectorXd> time() { return {time_, n_}; }                       // n samples
  Eigen::Map<Eigen::VectorXcd> spectrum() { return {spectrum_, n_ / 2 + 1}; }      // n/2 + 1 lines
  void forward();   // time -> spectrum
  void backward();  // spectrum -> time; overwrites the spectrum

 private:
  Eigen::Index n_;
  double* time_;
  std::complex<double>* spectrum_;
  const void* plans_;
};

// The calling thread's workspace of length n (made on first use, remade when n changes).
RealFftWorkspace& threadFftWorkspace(Eigen::Index n);

// Frequencies (Hz) of the nfft/2+1 lines of a one-sided spectrum at sample rate fs.
Eigen::VectorXd rfftFrequencies(Eigen::Index nfft, double fs);

// Smallest n >= minimum of the form 2^a 3^b 5^c (fast FFTW lengths).
Eigen::Index fastFftLength(Eigen::Index minimum);

// Smallest power of two >= minimum (at least 1).
Eigen::Index nextPowerOfTwo(Eigen::Index minimum);

}  // namespace spud::dsp
