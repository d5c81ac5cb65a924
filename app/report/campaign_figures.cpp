#include "app/report/campaign_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "app/plot/bar_chart.h"
#include "app/plot/heat_map.h"
#include "app/report/campaign_document.h"

namespace spud::report {

using nlohmann::ordered_json;

plot::FigurePtr makeFixityFigure(const ordered_json& campaign) {
  const std::pair<const char*, const char*> domains[] = {{"identification_time", "time domain"},
                                                         {"identification_frequency", "frequency domain"}};
  std::vector<std::string> labels;
  std::map<std::string, std::map<std::string, double>> kr;  // domain -> record -> kr
  double reference = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [step, name] : domains) {
    const ordered_json* r = stepResult(campaign, step);
    if (!r) continue;
    for (const auto& rec : (*r)["records"]) {
      const std::string label = rec.value("label", "?");
      if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
      kr[name][label] = rec["parameters"].value("support_kr", std::numeric_limits<double>::quiet_NaN());
    }
    reference = (*r)["summary"]["support_kr"].value("reference", reference);
  }
  if (labels.empty()) return nullptr;
  auto fig = std::make_shared<plot::BarChart>();
  fig->title = "Identified support fixity per shaker record";
  fig->xLabel = "record";
  fig->y.label = "support k_r (N m/rad)";
  for (const std::string& l : labels) fig->categories.push_back(QString::fromStdString(l));
  for (const auto& [step, name] : domains) {
    if (!kr.count(name)) continue;
    plot::BarGroup g;
    g.name = name;
    for (const std::string& l : labels) g.values.push_back(kr[name].count(l) ? kr[name][l] : std::numeric_limits<double>::quiet_NaN());
    fig->groups.push_back(g);
  }
  if (std::isfinite(reference)) {
    plot::BarGroup g;
    g.name = "spring test (static)";
    g.values.assign(labels.size(), reference);
    g.colour = QColor(150, 150, 150);
    fig->groups.push_back(g);
  }
  fig->valueLabels = false;
  return fig;
}

plot::FigurePtr makeGapMapFigure(const ordered_json& campaign) {
  const ordered_json* d = stepResult(campaign, "diagnosis");
  return d ? makeDiagnosisGapMapFigure(*d) : nullptr;
}

plot::FigurePtr makeDiagnosisGapMapFigure(const ordered_json& diagnosis) {
  if (!diagnosis.contains("baseline") || !diagnosis["baseline"].contains("map")) return nullptr;
  std::vector<std::string> channels;
  std::vector<std::pair<double, double>> bands;
  std::map<std::pair<std::string, double>, double> ratio;
  for (const auto& c : diagnosis["baseline"]["map"]) {
    if (c.value("stage", "") != "dynamic") continue;
    const std::string ch = c.value("channel", "");
    const double lo = c["band_hz"][0].get<double>(), hi = c["band_hz"][1].get<double>();
    if (std::find(channels.begin(), channels.end(), ch) == channels.end()) channels.push_back(ch);
    if (std::find(bands.begin(), bands.end(), std::make_pair(lo, hi)) == bands.end()) bands.emplace_back(lo, hi);
    const double floor = c.value("noise_floor", 0.0), gap = c.value("gap", 0.0);
    ratio[{ch, lo}] = floor > 0.0 ? gap / floor : std::numeric_limits<double>::quiet_NaN();
  }
  if (channels.empty()) return nullptr;
  std::sort(bands.begin(), bands.end());
  auto fig = std::make_shared<plot::HeatMap>();
  fig->title = "Gap map of the shaker records (after identification)";
  fig->xLabel = "band (Hz)";
  fig->yLabel = "channel";
  fig->colourLabel = "gap / noise floor";
  fig->logColour = true;
  fig->rows = static_cast<int>(channels.size());
  fig->columns = static_cast<int>(bands.size());
  for (const auto& ch : channels) fig->rowLabels.push_back(QString::fromStdString(ch));
  for (const auto& [lo, hi] : bands) fig->columnLabels.push_back(QString::number(lo, 'f', 0));
  for (const auto& ch : channels)
    for (const auto& [lo, hi] : bands) {
      const auto it = ratio.find({ch, lo});
      fig->values.push_back(it == ratio.end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
    }
  return fig;
}

}  // namespace spud::report
