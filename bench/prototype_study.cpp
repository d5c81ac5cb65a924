// The thesis's numerical study on the prototype (chapter 3, Tables 3.6 and 4.7): support
// fixity of substructure 2, the Magellan jack-up's windward leg from the spudcan (0 m) to
// its 60 m node, wholly under 92 m of water, identified from accelerations alone while
// JONSWAP waves load the leg (a study, not a test: minutes per configuration).
//
//   spudlab-prototype-study [--records N] [--noise 0,5,10] [--domains time,frequency]
//                           [--compensation on,off] [--runs R] [--generations G] [--threads T]
//
// Per configuration it prints the support_kr mean error over the records and the error of
// the mean (the study's two measures), against Table 3.6 (time: 0.018%, 8.11%, 13.73% at
// 0/5/10% noise) and Table 4.7 (frequency: 5.10%, 8.23%, 14.9%).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/identification/identify.h"
#include "core/identification/prototype_substructure.h"

using namespace spud;
using namespace spud::ident;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int records = 10, runs = 15, generations = 100, threads = 2;
  std::vector<std::string> noises{"0", "5", "10"}, domains{"time", "frequency"}, compensation{"on", "off"};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--records") records = std::stoi(v);
    else if (a == "--noise") noises = split(v);
    else if (a == "--domains") domains = split(v);
    else if (a == "--compensation") compensation = split(v);
    else if (a == "--runs") runs = std::stoi(v);
    else if (a == "--generations") generations = std::stoi(v);
    else if (a == "--threads") threads = std::stoi(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const PrototypeSubstructure2 proto;
  const ReducedSubstructure reduced = proto.reduced();
  const SubstructureParameters& truth = proto.truth;
  std::printf("substructure 2: %zu internal accelerometers, truth kr %.4g N m/rad, alpha %.4g 1/s, beta %.4g s\n", proto.internal.size(),
              truth.supportKr, truth.alpha, truth.beta);
  const std::vector<Unknown> unknowns{{"support_kr", truth.supportKr / 2, truth.supportKr * 2},
                                      {"alpha", truth.alpha / 2, truth.alpha * 2},
                                      {"beta", truth.beta / 2, truth.beta * 2}};
  for (const std::string& noise : noises) {
    std::vector<SubstructureRecord> recs;
    for (int r = 0; r < records; ++r) {
      WaveRecordOptions wo;
      wo.noisePercent = std::stod(noise);
      wo.seed = static_cast<std::uint64_t>(r + 1);
      recs.push_back(proto.record(wo));
    }
    for (const std::string& domain : domains)
      for (const std::string& comp : compensation) {
        IdentifyOptions o;
        o.domain = domain == "time" ? Domain::Time : Domain::Frequency;
        o.objective = prototypeObjectiveOptions();
        o.objective.compensateNoise = comp == "on";
        o.ga.runs = runs;
        o.ga.generations = generations;
        o.ga.threads = threads;
        std::vector<double> krs, ses;
        const auto t0 = std::chrono::steady_clock::now();
        for (const SubstructureRecord& rec : recs) {
          o.ga.seed = krs.size() + 1;
          const RecordIdentification id = identifyRecord(reduced, rec, truth, unknowns, o);
          krs.push_back(id.parameters.supportKr);
          const auto se = id.stdErrors.find("support_kr");
          ses.push_back(se == id.stdErrors.end() ? std::nan("") : se->second);
        }
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const ParameterSummary sum = summarize(krs, truth.supportKr);
        std::printf("noise %s%%, %s, compensation %s: support_kr mean error %.3f%%, error of the mean %.3f%% (%d records, %.0f s); kr/truth:",
                    noise.c_str(), domain.c_str(), comp.c_str(), sum.meanErrorPct, sum.errorOfMeanPct, records, secs);
        for (double k : krs) std::printf(" %.4f", k / truth.supportKr);
        // The scatter against the fits' own standard errors (delta method at each optimum):
        // an RMS error near the RMS standard error says the estimator is as good as its
        // objective's curvature allows.
        double e2 = 0.0, s2 = 0.0;
        for (size_t r = 0; r < krs.size(); ++r)
          e2 += std::pow(krs[r] / truth.supportKr - 1, 2), s2 += std::pow(ses[r] / truth.supportKr, 2);
        std::printf("; RMS error %.3f%%, RMS standard error %.3f%%\n", 100 * std::sqrt(e2 / krs.size()), 100 * std::sqrt(s2 / krs.size()));
        std::fflush(stdout);
      }
  }
  return 0;
}
