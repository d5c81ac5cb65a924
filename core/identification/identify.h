#pragma once
// Identification of one record and of a set of records: a global search (SSRM over iGAMAS, or
// pagmo's CMA-ES or DE for comparison) on the
// chosen domain's fitness, then a Ceres Levenberg-Marquardt polish on the residual vector
// behind it, standard errors from the Jacobian at the optimum, identifiability flags and
// bound hits; over records, the study's two error measures.
#include <map>
#include <string>
#include <vector>

#include "core/identification/ga/global_search.h"
#include "core/identification/objectives.h"

namespace spud::ident {

enum class Domain { Time, Frequency };

struct Unknown {
  std::string name;  // support_kr, alpha, beta
  double min = 0.0, max = 0.0;
};

struct IdentifyOptions {
  Domain domain = Domain::Time;
  Optimizer optimizer = Optimizer::Ssrm;  // the global search (ga/global_search.h)
  GaOptions ga;
  ObjectiveOptions objective;
  bool polish = true;
  int polishIterations = 50;  // Levenberg-Marquardt iterations of the polish
  // Earlier results that start the search (thesis sections 3.4, 4.4: the damaged state is
  // identified starting from the undamaged identification). Each becomes an individual of
  // species 1 and of half of species 4 in every iGAMAS run; values outside the search
  // bounds are clipped onto them.
  std::vector<SubstructureParameters> startFrom;
};

struct RecordIdentification {
  std::string label;
  SubstructureParameters parameters;
  std::map<std::string, double> stdErrors;
  std::map<std::string, std::map<std::string, double>> correlations;
  std::vector<std::string> atBound;        // unknowns that ended within 0.5% of a search bound
  std::vector<std::string> unidentifiable; // standard error above half the value, or |correlation| > 0.99
  double fitness = 0.0;
  long evaluations = 0;
  bool polished = false;
  std::string polishMessage;
  bool cancelled = false;
  // What the technician must know about this result, each naming the parameter values
  // involved: a bound hit, a local refinement that did not converge, standard errors
  // that cannot be computed (singular sensitivity).
  std::vector<std::string> warnings;
};

// Validates the unknowns (known names, min < max) before any computation.
void validateUnknowns(const std::vector<Unknown>& unknowns);

// Throws spud::NumericalError (naming the record, the parameter values and the model's
// own reason) when no parameter set inside the search limits could be evaluated, or when
// the residuals at the result are not finite.
RecordIdentification identifyRecord(const ReducedSubstructure& model, const SubstructureRecord& rec,
                                    const SubstructureParameters& start, const std::vector<Unknown>& unknowns,
                                    const IdentifyOptions& opt, const ProgressFn& progress = {});

// One parameter set for several records of the same substructure, fitted together: the
// frequency domain pools their spectra (FrequencyDomainObjective's pooled form), the time
// domain sums their eq. 3.5 terms. The result's label is jointLabel of the records' labels.
// Against errors in variables (issue 6, trap 3): the interface spectra's estimation error,
// which the resonance of T amplifies, falls with the number of segments averaged.
RecordIdentification identifyRecords(const ReducedSubstructure& model, const std::vector<const SubstructureRecord*>& records,
                                     const SubstructureParameters& start, const std::vector<Unknown>& unknowns,
                                     const IdentifyOptions& opt, const ProgressFn& progress = {});

// The label of records identified together: theirs joined by "+" ("F1+F2").
std::string jointLabel(const std::vector<std::string>& labels);

// The mean of identified parameter sets (the undamaged state that damage detection starts
// from). Throws InputError when there are none.
SubstructureParameters meanParameters(const std::vector<SubstructureParameters>& sets);

struct ParameterSummary {
  double mean = 0.0, std = 0.0;
  double reference = 0.0;       // e.g. the static-test value of support_kr (0: none)
  double meanErrorPct = 0.0;    // mean over records of |K_i - K_ref| / K_ref
  double errorOfMeanPct = 0.0;  // |mean K - K_ref| / K_ref
};
ParameterSummary summarize(const std::vector<double>& values, double reference);

// Damage (eq. 3.7): D_i = (K_d,i - K_u) / K_u for each damaged-state value K_d,i against the
// undamaged K_u, with their mean and sample standard deviation (negative: a loss of
// stiffness). Throws InputError when K_u is not positive.
struct DamageSummary {
  double undamaged = 0.0;
  std::vector<double> perRecord;
  double mean = 0.0, std = 0.0;
};
DamageSummary damageIndex(const std::vector<double>& damaged, double undamaged);

double parameterValue(const SubstructureParameters& p, const std::string& name);
// The SI unit of an unknown: "N m/rad" (support_kr), "1/s" (alpha), "s" (beta); "" else.
const char* unknownUnit(const std::string& name);

// The parameters of a GA individual: genes in [0, 1] mapped linearly onto each unknown's
// bounds (GenerationReport::best and ::limits are in these units), the rest from `start`.
SubstructureParameters parametersFromGenes(const Eigen::VectorXd& genes, const SubstructureParameters& start,
                                           const std::vector<Unknown>& unknowns);

}  // namespace spud::ident
