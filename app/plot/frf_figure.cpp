#include "app/plot/frf_figure.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/session/session_model.h"
#include "core/analysis/frequency_response.h"
#include "core/analysis/modal.h"
#include "core/model/damping.h"
#include "core/util/error.h"

namespace spud::plot {

namespace {

QString where(const Location& l, const RigSpec& rig) {
  if (l.isHull()) return "hull";
  const std::string id = l.leg >= 0 && l.leg < static_cast<int>(rig.legs.size()) ? rig.legs[l.leg].id : std::to_string(l.leg);
  return QString("leg %1 h=%2 m").arg(QString::fromStdString(id)).arg(l.height, 0, 'g', 3);
}

}  // namespace

std::vector<FrfCurve> computeAccelerationFrfs(const Session& s, const FrfOptions& o) {
  const FrameModel model = buildSessionModel(s);
  const StructuralMatrices m = structuralMatrices(model);
  Location force = Location::hull();
  for (const ChannelSpec& c : s.channels)
    if (c.quantity == "force") {
      force = c.at;
      break;
    }
  std::vector<OutputSpec> outputs;
  std::vector<QString> labels;
  bool hullX = false;
  for (std::size_t i = 0; i < s.channels.size(); ++i) {
    const ChannelSpec& c = s.channels[i];
    if (c.quantity != "acceleration_x" && c.quantity != "acceleration_y") continue;
    outputs.push_back(outputForQuantity(c.quantity, c.at, "channels[" + std::to_string(i) + "].quantity"));
    labels.push_back(QString("%1 %2 %3").arg(QString::fromStdString(c.channel), c.quantity == "acceleration_x" ? "a_x" : "a_y",
                                             where(c.at, s.rig)));
    if (c.at.isHull() && c.quantity == "acceleration_x") hullX = true;
  }
  if (!hullX) {
    outputs.insert(outputs.begin(), OutputSpec{Location::hull(), Component::U, Derivative::Acceleration, "hull a_x"});
    labels.insert(labels.begin(), "hull a_x");
  }
  Eigen::MatrixXd B(model.dofCount(), 1);
  B.col(0) = forcePattern(model, force);
  const ModalTransfer H(model, m, outputs, B);

  double lo, hi;
  if (o.lowHz && o.highHz) {
    lo = *o.lowHz, hi = *o.highHz;
  } else {
    const Eigen::VectorXd f = modalAnalysis(model).frequencyHz();
    lo = o.lowHz.value_or(f[0] / 5);
    hi = o.highHz.value_or(1.5 * f[std::min<Eigen::Index>(7, f.size() - 1)]);
    if (s.identification) hi = std::max(hi, 1.2 * s.identification->bandHighHz);
  }
  if (!(lo > 0) || !(hi > lo)) throw InputError("frequency range", "needs 0 < low < high Hz");
  const int n = std::max(2, o.points);
  std::vector<FrfCurve> curves(outputs.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    curves[k].label = labels[k];
    curves[k].frequencyHz.resize(n);
    curves[k].magnitude.resize(n);
  }
  for (int i = 0; i < n; ++i) {
    const double f = lo * std::pow(hi / lo, i / double(n - 1));
    const Eigen::MatrixXcd h = H.at(2 * std::numbers::pi * f);
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      curves[k].frequencyHz[i] = f;
      curves[k].magnitude[i] = std::abs(h(static_cast<Eigen::Index>(k), 0));
    }
  }
  return curves;
}

std::shared_ptr<LinePlot> makeFrfFigure(const Session& s, const FrfOptions& o) {
  auto plot = std::make_shared<LinePlot>();
  plot->title = QString("Acceleration FRFs, force at %1: %2")
                    .arg([&] {
                      for (const ChannelSpec& c : s.channels)
                        if (c.quantity == "force") return where(c.at, s.rig);
                      return QString("hull");
                    }())
                    .arg(QString::fromStdString(s.rig.name.empty() ? s.name : s.rig.name));
  plot->x = {"frequency (Hz)", true, {}, {}};
  plot->y = {"|H| ((m/s²)/N)", true, {}, {}};
  for (FrfCurve& c : computeAccelerationFrfs(s, o)) {
    Series ser;
    ser.name = c.label;
    ser.x = std::move(c.frequencyHz);
    ser.y = std::move(c.magnitude);
    plot->series.push_back(std::move(ser));
  }
  // Antiresonance notches would squash the plot: show six decades below the peak.
  double top = 0;
  for (const Series& ser : plot->series)
    for (double v : ser.y) top = std::max(top, v);
  if (top > 0) plot->y.min = top * 1e-6;
  if (s.identification && s.identification->bandHighHz > s.identification->bandLowHz)
    plot->spans.push_back({s.identification->bandLowHz, s.identification->bandHighHz, "identification band"});
  return plot;
}

}  // namespace spud::plot
