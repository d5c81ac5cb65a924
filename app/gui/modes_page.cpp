#include "app/gui/modes_page.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <numbers>
#include <utility>

#include "app/gui/background_job.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/gui/status_text.h"
#include "app/plot/rig_figure.h"
#include "core/model/damping.h"
#include "core/session/session_model.h"

namespace spud::gui {

namespace {
constexpr int kShown = 12;
}

ModesPage::ModesPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  job_ = new BackgroundJob(this);
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  status_ = new QLabel;
  status_->setObjectName("modesStatus");
  status_->setWordWrap(true);
  left->addWidget(status_);
  table_ = new QTableWidget(0, 4);
  table_->setObjectName("modesTable");
  table_->setHorizontalHeaderLabels({tr("Mode"), tr("Frequency (Hz)"), tr("ω (rad/s)"), tr("Damping ratio")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  left->addWidget(table_, 1);
  layout->addLayout(left, 2);
  plot_ = new PlotWidget;
  plot_->setObjectName("modeShape");
  plot_->setPlaceholder(tr("Computing modes…"));
  layout->addWidget(plot_, 3);
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) { showMode(row); });
  connect(doc_, &SessionDocument::rigChanged, this, &ModesPage::recompute);
  connect(doc_, &SessionDocument::sessionReplaced, this, &ModesPage::recompute);
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) {
    status_->setText(errorHtml(m));
    table_->setRowCount(0);
    plot_->setFigure(nullptr);
    plot_->setPlaceholder(m);
    if (std::exchange(again_, false)) recompute();
  });
  recompute();
}

int ModesPage::modeCount() const { return table_->rowCount(); }

void ModesPage::recompute() {
  if (job_->running()) {
    again_ = true;  // the rig changed while computing: run once more with the new one
    return;
  }
  const Session s = doc_->session();
  auto out = std::make_shared<std::shared_ptr<Result>>();
  status_->setText(tr("Computing modes…"));
  QObject* ctx = new QObject(this);
  connect(job_, &BackgroundJob::finished, ctx, [this, out, ctx] {
    disconnect(job_, nullptr, ctx, nullptr);
    ctx->deleteLater();
    result_ = *out;
    const ModalResult& m = result_->modes;
    const Eigen::VectorXd f = m.frequencyHz();
    const RigSpec& rig = result_->model.rig();
    const int n = std::min<int>(kShown, static_cast<int>(f.size()));
    table_->setRowCount(n);
    for (int k = 0; k < n; ++k) {
      QString zeta = "-";
      if (rig.damping.type == DampingSpec::Type::Rayleigh)
        zeta = QString::number(rayleighRatio(rig.damping.alpha, rig.damping.beta, m.omega[k]), 'g', 3);
      const QStringList cells{QString::number(k + 1), QString::number(f[k], 'f', 3), QString::number(m.omega[k], 'f', 2), zeta};
      for (int c = 0; c < cells.size(); ++c) table_->setItem(k, c, new QTableWidgetItem(cells[c]));
    }
    status_->setText(tr("%1 DOFs; first %2 of %3 modes").arg(result_->model.dofCount()).arg(n).arg(f.size()));
    if (n > 0) {
      table_->setCurrentCell(0, 0);
      showMode(0);
    }
    emit computed();
    if (std::exchange(again_, false)) recompute();
  });
  connect(job_, &BackgroundJob::failed, ctx, [this, ctx] {
    disconnect(job_, nullptr, ctx, nullptr);
    ctx->deleteLater();
  });
  job_->start(tr("Modal analysis"), [s, out](JobContext& c) {
    c.report(0.0, "assembling");
    FrameModel model = buildSessionModel(s);
    c.report(0.5, "solving the eigenproblem");
    ModalResult r = modalAnalysis(model);
    *out = std::make_shared<Result>(Result{std::move(model), std::move(r)});
    c.report(1.0, "done");
  });
}

void ModesPage::showMode(int k) {
  if (!result_ || k < 0 || k >= result_->modes.omega.size()) return;
  std::optional<SubstructureSpec> iface;
  if (doc_->session().identification) iface = doc_->session().identification->substructure;
  auto fig = std::make_shared<plot::RigFigure>(result_->model, std::vector<ChannelSpec>{}, iface);
  fig->setShowLabels(false);
  fig->setModeShape(result_->modes.phi.col(k),
                    tr("mode %1: %2 Hz").arg(k + 1).arg(result_->modes.frequencyHz()[k], 0, 'f', 3));
  plot_->setFigure(fig);
}

}  // namespace spud::gui
