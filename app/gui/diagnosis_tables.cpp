#include "app/gui/diagnosis_tables.h"

#include <QHeaderView>
#include <QStringList>
#include <QTableWidget>
#include <cmath>

#include "app/gui/palette.h"

namespace spud::gui {

namespace {

QTableWidgetItem* textItem(const QString& text, const QString& tip = {}) {
  auto* item = new QTableWidgetItem(text);
  item->setToolTip(tip.isEmpty() ? text : tip);
  return item;
}

QTableWidgetItem* numberItem(double v, int digits = 4) {
  auto* item = new QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("–"));
  item->setData(Qt::UserRole, v);
  return item;
}

// A standard error worth a number: finite and positive. An infinite one means the data the
// effect was fitted to do not determine it; zero, that none was computed.
bool shownError(double se) { return std::isfinite(se) && se > 0.0; }
QString unshownError(double se) { return std::isinf(se) ? QObject::tr("undetermined") : QStringLiteral("–"); }

QString joined(const std::vector<std::string>& items, const QString& separator) {
  QStringList list;
  for (const std::string& s : items) list << QString::fromStdString(s);
  return list.join(separator);
}

void setColumns(QTableWidget* t, const QStringList& headers, const QStringList& tips) {
  t->setColumnCount(static_cast<int>(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  for (int c = 0; c < tips.size(); ++c) t->horizontalHeaderItem(c)->setToolTip(tips[c]);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->verticalHeader()->hide();
}

}  // namespace

void setupStageTable(QTableWidget* t) {
  setColumns(t,
             {QObject::tr("stage"), QObject::tr("measurements"), QObject::tr("gap (–)"), QObject::tr("noise floor (–)"),
              QObject::tr("z (σ)"), QObject::tr("gap?"), QObject::tr("details")},
             {QObject::tr("static: sway stiffness and the spring test; impact: natural frequencies; dynamic: the shaker "
                          "records below the interface; fixity: the support's k_r from the shaker records against the spring test"),
              QObject::tr("Measurements (static, impact) or channel-line terms (dynamic) the gap sums"),
              QObject::tr("Static, impact, fixity: χ²/n of (model − measured)/u. Dynamic: relative residual of the "
                          "force-to-response transfer, Σ|S_rf|² / Σ|S_yf|², on held-out records. Dimensionless."),
              QObject::tr("What noise alone leaves: 1 for χ²/n; Σ S_rr S_ff / n_eff / Σ|S_yf|² for the dynamic stage"),
              QObject::tr("Gap above its floor in standard deviations of the floor"),
              QObject::tr("Significant: z above the threshold (3 σ) and, for the dynamic stage, an excess of at least 1%"),
              QObject::tr("One line per measurement")});
}

void setupCandidateTable(QTableWidget* t) {
  setColumns(t,
             {QObject::tr("rank"), QObject::tr("effect"), QObject::tr("parameter"), QObject::tr("value"), QObject::tr("± SE"),
              QObject::tr("unit"), QObject::tr("held-out shrink (%)"), QObject::tr("significant"), QObject::tr("ΔBIC (–)"),
              QObject::tr("BIC (–)"), QObject::tr("support k_r after (N m/rad)"), QObject::tr("fitted on"), QObject::tr("checked on")},
             {QObject::tr("Best first: significant, then not at a search bound, then by shrink"),
              QObject::tr("Candidate unmodelled effect (channel it acts on)"), QObject::tr("The effect's one parameter"),
              QObject::tr("Fitted value, in the unit column's unit"),
              QObject::tr("One standard error of the fitted value (–: the rig-only fits give none)"),
              QObject::tr("SI unit of the value and its standard error"),
              QObject::tr("100 (1 − total z after / total z before) over every stage, held-out data only"),
              QObject::tr("Removes more than 3 σ and at least 20% of the gap on held-out data"),
              QObject::tr("BIC with the effect minus BIC of the session's model on the same data: negative favours the effect"),
              QObject::tr("Bayesian information criterion of the fit with the effect"),
              QObject::tr("Support rotational stiffness identified with the effect added, N m/rad"),
              QObject::tr("Stages the effect's parameter was fitted on"), QObject::tr("Held-out data it was checked on")});
}

void fillStageTable(QTableWidget* t, const diag::DiagnosisReport& r) {
  t->setRowCount(static_cast<int>(r.stages.size()));
  for (int i = 0; i < t->rowCount(); ++i) {
    const diag::StageGap& g = r.stages[static_cast<std::size_t>(i)];
    const QString details = joined(g.details, QStringLiteral("; "));
    t->setItem(i, 0, textItem(QString::fromStdString(g.stage)));
    if (g.measurements == 0) {
      t->setItem(i, 1, numberItem(0));
      t->setItem(i, 5, textItem(QObject::tr("no data")));
      t->setItem(i, 6, textItem(details));
      continue;
    }
    t->setItem(i, 1, numberItem(g.measurements, 9));
    t->setItem(i, 2, numberItem(g.gap));
    t->setItem(i, 3, numberItem(g.noiseFloor));
    t->setItem(i, 4, numberItem(g.z));
    auto* flag = textItem(g.significant ? QObject::tr("GAP") : QObject::tr("at the noise floor"));
    if (g.significant) flag->setForeground(statusColour(StatusTone::Error));
    t->setItem(i, 5, flag);
    t->setItem(i, 6, textItem(details, joined(g.details, QStringLiteral("\n"))));
  }
  t->resizeColumnsToContents();
}

const diag::CandidateResult* hypothesisAtRow(const diag::DiagnosisReport& r, int row) {
  const int singles = static_cast<int>(r.candidates.size()), pairs = static_cast<int>(r.pairs.size());
  if (row >= 0 && row < singles) return &r.candidates[static_cast<std::size_t>(row)];
  if (row >= singles && row < singles + pairs) return &r.pairs[static_cast<std::size_t>(row - singles)];
  return nullptr;
}

void fillCandidateTable(QTableWidget* t, const diag::DiagnosisReport& r) {
  const int singles = static_cast<int>(r.candidates.size());
  const int tested = singles + static_cast<int>(r.pairs.size());
  t->setRowCount(tested + static_cast<int>(r.notTested.size()));
  for (int i = 0; i < tested; ++i) {
    const diag::CandidateResult& c = *hypothesisAtRow(r, i);
    const bool fitted = !c.fittedOn.empty();
    // Pairs follow the single candidates, ranked among themselves: "pair 1", ...
    t->setItem(i, 0, i < singles ? numberItem(i + 1) : textItem(QObject::tr("pair %1").arg(i - singles + 1)));
    t->setItem(i, kCandidateEffectColumn, textItem(QString::fromStdString(c.name())));
    std::vector<diag::EffectFit> parts{c.first()};
    parts.insert(parts.end(), c.also.begin(), c.also.end());
    QStringList names, values, errors, units;
    for (const diag::EffectFit& e : parts) {
      names << QString::fromStdString(e.parameter);
      values << QString::number(e.value, 'g', 5);
      errors << (shownError(e.stdError) ? QString::number(e.stdError, 'g', 3) : unshownError(e.stdError));
      units << QString::fromStdString(e.unit);
    }
    const QString sep = QStringLiteral("; ");
    t->setItem(i, 2, textItem(names.join(sep)));
    auto* value = !fitted ? textItem(QObject::tr("not fitted")) : parts.size() == 1 ? numberItem(c.value, 5) : textItem(values.join(sep));
    if (!c.atBound.empty()) {
      value->setForeground(statusColour(StatusTone::Warning));
      value->setToolTip(QObject::tr("At a search bound: %1").arg(joined(c.atBound, QStringLiteral(", "))));
    }
    t->setItem(i, 3, value);
    t->setItem(i, 4, parts.size() > 1 ? textItem(errors.join(sep))
                     : fitted && shownError(c.stdError) ? numberItem(c.stdError, 3) : textItem(fitted ? unshownError(c.stdError) : QStringLiteral("–")));
    t->setItem(i, 5, textItem(units.join(sep)));
    t->setItem(i, 6, numberItem(c.heldoutShrinkPct, 4));
    auto* sig = textItem(c.significant ? QObject::tr("yes") : c.validated ? QObject::tr("no") : QObject::tr("not checked"));
    if (c.significant) sig->setForeground(statusColour(StatusTone::Good));
    if (!c.also.empty()) {
      sig->setToolTip(c.beatsSingle ? QObject::tr("Explains significantly more than %1 alone").arg(QString::fromStdString(c.first().name()))
                                    : QObject::tr("Does not explain significantly more than %1 alone").arg(QString::fromStdString(c.first().name())));
      if (!c.beatsSingle) sig->setForeground(statusColour(StatusTone::Muted));
    }
    t->setItem(i, 7, sig);
    t->setItem(i, 8, fitted ? numberItem(c.bic - c.bicBaseline, 5) : textItem(QStringLiteral("–")));
    t->setItem(i, 9, fitted ? numberItem(c.bic, 5) : textItem(QStringLiteral("–")));
    t->setItem(i, 10, numberItem(c.supportKrAfter, 5));
    t->setItem(i, 11, textItem(joined(c.fittedOn, QStringLiteral(", "))));
    t->setItem(i, 12, textItem(joined(c.checkedOn, QStringLiteral("; "))));
  }
  for (int k = 0; k < static_cast<int>(r.notTested.size()); ++k) {
    const diag::NotTested& n = r.notTested[static_cast<std::size_t>(k)];
    const int row = tested + k;
    t->setItem(row, kCandidateEffectColumn, textItem(QString::fromStdString(n.effect)));
    t->setItem(row, 7, textItem(QObject::tr("not testable")));
    t->setItem(row, 12, textItem(QString::fromStdString(n.reason)));
    for (int c = 0; c < t->columnCount(); ++c)
      if (QTableWidgetItem* item = t->item(row, c)) item->setForeground(statusColour(StatusTone::Muted));
  }
  t->resizeColumnsToContents();
}

}  // namespace spud::gui
