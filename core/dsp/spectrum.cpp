#include "core/dsp/spectrum.h"

#include <string>

#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::dsp {

Spectrum zeroPaddedSpectrum(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, Eigen::Index nfft) {
  if (nfft < x.size() || x.size() == 0)
    throw Error("zero-padded spectrum: nfft (" + std::to_string(nfft) + ") must be >= the signal length (" +
                std::to_string(x.size()) + ") > 0");
  Spectrum s;
  s.X = rfft(x, nfft);
  s.frequency = rfftFrequencies(nfft, fs);
  s.signalLength = x.size();
  s.nfft = nfft;
  return s;
}

Eigen::VectorXd Spectrum::amplitude() const {
  Eigen::VectorXd a = 2.0 * X.cwiseAbs() / static_cast<double>(signalLength);
  a[0] *= 0.5;
  if (nfft % 2 == 0) a[a.size() - 1] *= 0.5;
  return a;
}

}  // namespace spud::dsp
