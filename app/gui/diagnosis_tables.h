#pragma once
// The tables of the diagnosis page, filled from the core's report: the stage summary
// (static, impact, shaker and fixity gaps with their noise floors) and the candidate
// ranking (held-out shrink, significance, BIC, the effect's parameter with its standard
// error and the support fixity after it), effects that were not tested at the end.
#include "calibration/diagnosis/diagnosis.h"

class QTableWidget;

namespace spud::gui {

// Sets the columns (with SI units and tooltips) of empty tables.
void setupStageTable(QTableWidget* t);
void setupCandidateTable(QTableWidget* t);

void fillStageTable(QTableWidget* t, const diag::DiagnosisReport& r);
// One row per single candidate (ranked), then per pair (ranked), then per effect not tested.
void fillCandidateTable(QTableWidget* t, const diag::DiagnosisReport& r);
// The hypothesis shown in a row of that table (null for the rows of effects not tested).
const diag::CandidateResult* hypothesisAtRow(const diag::DiagnosisReport& r, int row);

// Column of the candidate table holding the effect's name (tests look rows up by it).
constexpr int kCandidateEffectColumn = 1;

}  // namespace spud::gui
