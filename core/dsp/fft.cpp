#include "core/dsp/fft.h"

#include <fftw3.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "core/util/error.h"

namespace spud::dsp {
namespace {

#include "core/dsp/fft_wisdom.inc"  // kShippedWisdom

// Plans are made once per length on aligned scratch arrays and executed with the new-array
// interface, which FFTW documents as thread-safe. Every plan is deterministic: the same plan,
// hence the same bits, on every run, which seeded identifications and resumed checkpoints
// rely on. So no plan is measured at run time (FFTW_MEASURE picks by timing, and two runs
// could pick differently):
// - the time-domain objective's workspaces (RealFftWorkspace, six transforms per
//   evaluation) take FFTW_PATIENT plans from wisdom made once and shipped
//   (fft_wisdom.inc, bench/fft_wisdom.cpp). At 8192 points the c2r transform takes 9.6 us
//   with them against 19.8 us with FFTW_ESTIMATE, the r2c 9.6 against 12.1 (this VM);
// - everything else, and the workspaces where the shipped wisdom does not apply (other
//   lengths, a CPU or FFTW build without its codelets), plans with FFTW_ESTIMATE.
struct PlanPair {
  fftw_plan forward = nullptr;
  fftw_plan backward = nullptr;
};

std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

enum class Layout { Unaligned, Portable, Aligned };

const PlanPair& plansFor(Eigen::Index n, Layout layout) {
  // Never destroyed: the plans live as long as the process, so a transform running while
  // the program exits finds its plan, and LeakSanitizer sees them reachable.
  static auto& cache = *new std::map<std::pair<Eigen::Index, Layout>, PlanPair>;
  std::lock_guard<std::mutex> lock(plannerMutex());
  auto it = cache.find({n, layout});
  if (it != cache.end()) return it->second;
  double* in = fftw_alloc_real(static_cast<size_t>(n));
  fftw_complex* out = fftw_alloc_complex(static_cast<size_t>(n / 2 + 1));
  PlanPair p;
  if (layout == Layout::Aligned && fftw_import_wisdom_from_string(kShippedWisdom)) {
    // Wisdom only, never a measurement; then forgotten, so that no other plan uses it.
    p.forward = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_PATIENT | FFTW_WISDOM_ONLY);
    p.backward = fftw_plan_dft_c2r_1d(static_cast<int>(n), out, in, FFTW_PATIENT | FFTW_WISDOM_ONLY);
    fftw_forget_wisdom();
  }
  // FFTW picks SIMD kernels by CPU, which can change the last bit between machines;
  // portable plans give up SIMD so that generated signals are bit-identical everywhere.
  // Aligned plans run only on fftw_alloc'd arrays (RealFftWorkspace), like the ones planned on.
  const unsigned flags = FFTW_ESTIMATE | (layout == Layout::Aligned ? 0u : FFTW_UNALIGNED) |
                         (layout == Layout::Portable ? FFTW_NO_SIMD : 0u);
  if (!p.forward) p.forward = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, flags);
  if (!p.backward) p.backward = fftw_plan_dft_c2r_1d(static_cast<int>(n), out, in, flags);
  fftw_free(in);
  fftw_free(out);
  if (!p.forward || !p.backward) throw NumericalError("FFTW could not plan a transform of length " + std::to_string(n));
  return cache.emplace(std::make_pair(n, layout), p).first->second;
}

const PlanPair& plansFor(Eigen::Index n, bool portable) { return plansFor(n, portable ? Layout::Portable : Layout::Unaligned); }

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

RealFftWorkspace::RealFftWorkspace(Eigen::Index n)
    : n_(n),
      time_(fftw_alloc_real(static_cast<size_t>(std::max<Eigen::Index>(n, 1)))),
      spectrum_(reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(static_cast<size_t>(n / 2 + 1)))),
      plans_(nullptr) {
  if (n < 2) throw Error("RealFftWorkspace: the transform length must be at least 2, got " + std::to_string(n));
  if (!time_ || !spectrum_) throw NumericalError("FFTW could not allocate a transform of length " + std::to_string(n));
  plans_ = &plansFor(n, Layout::Aligned);
}

RealFftWorkspace::~RealFftWorkspace() {
  fftw_free(time_);
  fftw_free(spectrum_);
}

void RealFftWorkspace::forward() {
  fftw_execute_dft_r2c(static_cast<const PlanPair*>(plans_)->forward, time_, reinterpret_cast<fftw_complex*>(spectrum_));
}

void RealFftWorkspace::backward() {
  fftw_execute_dft_c2r(static_cast<const PlanPair*>(plans_)->backward, reinterpret_cast<fftw_complex*>(spectrum_), time_);
}

RealFftWorkspace& threadFftWorkspace(Eigen::Index n) {
  thread_local std::unique_ptr<RealFftWorkspace> ws;
  if (!ws || ws->size() != n) ws = std::make_unique<RealFftWorkspace>(n);
  return *ws;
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

Eigen::Index nextPowerOfTwo(Eigen::Index minimum) {
  Eigen::Index n = 1;
  while (n < minimum) n <<= 1;
  return n;
}

}  // namespace spud::dsp
