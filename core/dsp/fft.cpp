#include "core/dsp/fft.h"

#include <fftw3.h>

#include <map>
#include <mutex>
#include <utility>

#include "core/util/error.h"

namespace spud::dsp {
namespace {

// Plans are made once per length with FFTW_ESTIMATE (deterministic: the same plan,
// hence the same bits, on every run) on aligned scratch arrays and executed with the
// new-array interface, which FFTW documents as thread-safe.
struct PlanPair {
  fftw_plan forward = nullptr;
  fftw_plan backward = nullptr;
};

std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

const PlanPair& plansFor(Eigen::Index n, bool portable = false) {
  // Never destroyed: the plans live as long as the process, so a transform running while
  // the program exits finds its plan, and LeakSanitizer sees them reachable.
  static auto& cache = *new std::map<std::pair<Eigen::Index, bool>, PlanPair>;
  std::lock_guard<std::mutex> lock(plannerMutex());
  auto it = cache.find({n, portable});
  if (it != cache.end()) return it->second;
  double* in = fftw_alloc_real(static_cast<size_t>(n));
  fftw_complex* out = fftw_alloc_complex(static_cast<size_t>(n / 2 + 1));
  PlanPair p;
  // FFTW picks SIMD kernels by CPU, which can change the last bit between machines;
  // portable plans give up SIMD so that generated signals are bit-identical everywhere.
  const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED | (portable ? FFTW_NO_SIMD : 0u);
  p.forward = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, flags);
  p.backward = fftw_plan_dft_c2r_1d(static_cast<int>(n), out, in, flags);
  fftw_free(in);
  fftw_free(out);
  if (!p.forward || !p.backward) throw NumericalError("FFTW could not plan a transform of length " + std::to_string(n));
  return cache.emplace(std::make_pair(n, portable), p).first->second;
}

}  // namespace

Eigen::VectorXcd rfft(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index nfft, bool portable) {
  if (nfft < x.size() || nfft < 1)
    throw Error("rfft: transform length " + std::to_string(nfft) + " is shorter than the signal (" +
                std::to_string(x.size()) + " samples)");
  Eigen::VectorXd padded = Eigen::VectorXd::Zero(nfft);
  padded.head(x.size()) = x;
  Eigen::VectorXcd X(nfft / 2 + 1);
  fftw_execute_dft_r2c(plansFor(nfft, portable).forward, padded.data(), reinterpret_cast<fftw_complex*>(X.data()));
  return X;
}

Eigen::VectorXd irfft(const Eigen::Ref<const Eigen::VectorXcd>& X, Eigen::Index nfft, bool portable) {
  if (X.size() != nfft / 2 + 1)
    throw Error("irfft: " + std::to_string(X.size()) + " lines do not match a length-" + std::to_string(nfft) +
                " transform");
  Eigen::VectorXcd work = X;  // c2r destroys its input
  Eigen::VectorXd x(nfft);
  fftw_execute_dft_c2r(plansFor(nfft, portable).backward, reinterpret_cast<fftw_complex*>(work.data()), x.data());
  return x / static_cast<double>(nfft);
}

Eigen::VectorXd rfftFrequencies(Eigen::Index nfft, double fs) {
  return Eigen::VectorXd::LinSpaced(nfft / 2 + 1, 0.0, static_cast<double>(nfft / 2) * fs / static_cast<double>(nfft));
}

Eigen::Index fastFftLength(Eigen::Index minimum) {
  for (Eigen::Index n = std::max<Eigen::Index>(minimum, 1);; ++n) {
    Eigen::Index m = n;
    for (int p : {2, 3, 5})
      while (m % p == 0) m /= p;
    if (m == 1) return n;
  }
}

}  // namespace spud::dsp
