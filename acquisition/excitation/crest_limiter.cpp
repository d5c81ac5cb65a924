#include "acquisition/excitation/crest_limiter.h"

#include <cmath>
#include <sstream>

#include "acquisition/excitation/signal_stats.h"
#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {

// RMS over the active span, the definition the sidecar and the read-back report use.
double rmsOf(const Eigen::VectorXd& x) { return measureSignal(x).rms; }

void clipAt(Eigen::VectorXd& x, double level) { x = x.cwiseMax(-level).cwiseMin(level); }

}  // namespace

double crestFactor(const Eigen::VectorXd& x) { return measureSignal(x).crestFactor; }

Eigen::VectorXd repairSpectrum(const Eigen::VectorXd& core, const Eigen::VectorXd& target) {
  const Eigen::Index n = core.size();
  if (target.size() != n / 2 + 1)
    throw Error("crest limiter: a spectrum target of " + std::to_string(target.size()) +
                " lines does not fit a core of " + std::to_string(n) + " samples");
  Eigen::VectorXcd X = dsp::rfft(core, core.size(), /*portable=*/true);
  for (Eigen::Index k = 0; k < X.size(); ++k) {
    if (target[k] == 0.0) {
      X[k] = 0.0;
      continue;
    }
    const bool realLine = k == 0 || (n % 2 == 0 && k == n / 2);
    if (realLine) {
      X[k] = X[k].real() < 0.0 ? -target[k] : target[k];
    } else {
      const double a = std::abs(X[k]);
      // A line the clip emptied exactly keeps phase 0: any phase is as good.
      X[k] = a > 0.0 ? X[k] * (target[k] / a) : std::complex<double>(target[k], 0.0);
    }
  }
  return dsp::irfft(X, n, /*portable=*/true);
}

CrestLimitSummary limitCrestFactor(Eigen::VectorXd& core, const Eigen::VectorXd& target, const DriveRenderer& render,
                                   const CrestLimitOptions& opt, Eigen::VectorXd& drive) {
  CrestLimitSummary s;
  drive = render(core);
  s.initialCrest = s.crest = crestFactor(drive);
  // Repair lets clipped peaks grow back partly, so clipping exactly at the limit can
  // stall just above it. Whenever a pass gains less than 0.1 % of the limit, the clip
  // level is lowered by 1 % (down to 70 %); the schedule depends only on the signal, so
  // the result stays deterministic.
  double margin = 1.0;
  double previous = s.crest;
  while (s.crest > opt.limit && s.iterations < opt.maxIterations) {
    const double level = opt.limit * margin * rmsOf(drive);
    clipAt(core, level);
    core = repairSpectrum(core, target);
    drive = render(core);
    s.crest = crestFactor(drive);
    ++s.iterations;
    if (s.crest > previous - 1e-3 * opt.limit) margin = std::max(0.7, margin - 0.01);
    previous = s.crest;
  }
  if (s.crest <= opt.limit) return s;

  std::ostringstream why;
  why.precision(3);
  if (!opt.allowFinalClip) {
    why << "crest-factor limit " << opt.limit << " cannot be met by this periodic signal (best " << s.crest
        << " after " << s.iterations << " passes); raise the crest limit";
    throw InputError("crest_limit", why.str());
  }
  // Last resort: clip the drive itself. Clipping lowers the RMS too, so repeat on the
  // new RMS (a contraction: converges in a few passes).
  const Eigen::VectorXd before = drive;
  for (int i = 0; i < 100 && crestFactor(drive) > opt.limit; ++i)
    clipAt(drive, opt.limit * rmsOf(drive) * (1.0 - 1e-12));
  s.finalClip = true;
  s.crest = crestFactor(drive);
  const double change = (drive - before).squaredNorm() / before.squaredNorm();
  s.finalClipDistortionDb = change > 0.0 ? 10.0 * std::log10(change) : -400.0;
  if (s.crest > opt.limit || s.finalClipDistortionDb > opt.maxFinalClipDistortionDb) {
    why << "crest-factor limit " << opt.limit << " cannot be met without distorting the spectrum (clipping would change "
        << "the drive by " << s.finalClipDistortionDb << " dB, more than " << opt.maxFinalClipDistortionDb
        << " dB allowed); raise the crest limit (3 suits Gaussian random noise)";
    throw InputError("crest_limit", why.str());
  }
  return s;
}

}  // namespace spud::acq
