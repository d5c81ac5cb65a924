#pragma once
// Preview of a drive signal: the samples against time and their Welch PSD (log scale),
// with the generator's band shaded. Built from generated samples (the Excitation page,
// before anything is written) or from a WAV file read back (spudlab-cli plot excitation).
#include <Eigen/Core>
#include <QString>
#include <filesystem>
#include <optional>

#include "app/plot/figure_grid.h"
#include "core/dsp/welch.h"

namespace spud::plot {

struct ExcitationPreview {
  QString title;                 // file name and settings
  Eigen::VectorXd samples;       // FS
  double rateHz = 0.0;
  dsp::Psd psd;                  // FS^2/Hz; empty: not drawn
  std::optional<std::pair<double, double>> bandHz;
};

std::shared_ptr<FigureGrid> makeExcitationFigure(const ExcitationPreview& e);

// Welch PSD as the read-back report computes it (Hann, 50 %, segment near rate/4),
// over the active span of x.
dsp::Psd previewPsd(const Eigen::VectorXd& x, double rateHz);

// Reads the WAV (channel 1) with its read-back report; the band comes from the sidecar
// <name>.json when there is one. Throws InputError naming the file.
std::shared_ptr<FigureGrid> makeExcitationFigure(const std::filesystem::path& wav);

}  // namespace spud::plot
