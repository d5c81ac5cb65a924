#include "app/gui/rig_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/gui/palette.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/plot/rig_figure.h"
#include "core/model/builtin_rigs.h"
#include "core/session/session_model.h"
#include "core/util/error.h"

namespace spud::gui {

namespace {

enum LegColumn { Id, X, Length, Multiplicity, E, I, A, Density, SupportName, Kx, Ky, Kr, HullKr, SupportKr, ColumnCount };
const char* kLegHeaders[] = {"id",        "x (m)",       "length (m)",    "multiplicity",          "E (Pa)",
                             "I (m⁴)",    "A (m²)",      "density (kg/m³)", "support",             "kx (N/m)",
                             "ky (N/m)",  "kr (N m/rad)", "hull joint kr (N m/rad)", "support joint kr (N m/rad)"};
const char* kLegFields[] = {"id", "x", "length", "multiplicity", "E", "I", "A", "density", "support.name",
                            "support.kx", "support.ky", "support.kr", "joints.hull_kr", "joints.support_kr"};

QString fmt(double v) { return QString::number(v, 'g', 6); }
QString fmtOpt(const std::optional<double>& v) { return v ? fmt(*v) : QStringLiteral("rigid"); }

double parse(const QString& text, const std::string& field) {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok) throw InputError(field, "'" + text.toStdString() + "' is not a number");
  return v;
}

std::optional<double> parseOpt(const QString& text, const std::string& field) {
  const QString t = text.trimmed().toLower();
  if (t.isEmpty() || t == "rigid" || t == "null") return std::nullopt;
  return parse(text, field);
}

QLineEdit* edit(const QString& tip) {
  auto* e = new QLineEdit;
  e->setToolTip(tip);
  return e;
}

}  // namespace

RigPage::RigPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  templates_ = new QComboBox;
  for (const std::string& n : builtinRigNames()) templates_->addItem(QString::fromStdString(n));
  auto* useTemplate = new QPushButton(tr("Use template"));
  useTemplate->setToolTip(tr("Replace the rig by the built-in one (undoable)"));
  auto* undo = new QPushButton(tr("Undo"));
  auto* redo = new QPushButton(tr("Redo"));
  top->addWidget(new QLabel(tr("Template:")));
  top->addWidget(templates_);
  top->addWidget(useTemplate);
  top->addStretch();
  top->addWidget(undo);
  top->addWidget(redo);
  layout->addLayout(top);
  connect(useTemplate, &QPushButton::clicked, this, [this] {
    doc_->setRig(builtinSession(templates_->currentText().toStdString()).rig, tr("Use template %1").arg(templates_->currentText()));
  });
  connect(undo, &QPushButton::clicked, doc_->undoStack(), &QUndoStack::undo);
  connect(redo, &QPushButton::clicked, doc_->undoStack(), &QUndoStack::redo);
  connect(doc_->undoStack(), &QUndoStack::canUndoChanged, undo, &QWidget::setEnabled);
  connect(doc_->undoStack(), &QUndoStack::canRedoChanged, redo, &QWidget::setEnabled);
  undo->setEnabled(false);
  redo->setEnabled(false);

  auto* split = new QSplitter(Qt::Horizontal);
  auto* formSide = new QWidget;
  auto* formLayout = new QVBoxLayout(formSide);
  formLayout->setContentsMargins(0, 0, 0, 0);
  auto* general = new QGroupBox(tr("Rig"));
  auto* form = new QFormLayout(general);
  name_ = edit(tr("Name of the rig"));
  hullMass_ = edit(tr("Hull mass, kg"));
  hullInertia_ = edit(tr("Hull rotary inertia about its centre, kg m²"));
  hullRigid_ = new QCheckBox(tr("rigid hull (else a beam)"));
  damping_ = new QComboBox;
  damping_->addItems({"none", "rayleigh", "modal"});
  damping_->setToolTip(tr("Viscous damping model"));
  alpha_ = edit(tr("Rayleigh mass-proportional coefficient α, 1/s"));
  beta_ = edit(tr("Rayleigh stiffness-proportional coefficient β, s"));
  pDelta_ = new QCheckBox(tr("geometric stiffness (P-delta from the hull weight)"));
  maxElement_ = edit(tr("Largest beam element, m"));
  form->addRow(tr("name"), name_);
  form->addRow(tr("hull mass (kg)"), hullMass_);
  form->addRow(tr("hull rotary inertia (kg m²)"), hullInertia_);
  form->addRow(QString(), hullRigid_);
  form->addRow(tr("damping"), damping_);
  form->addRow(tr("α (1/s)"), alpha_);
  form->addRow(tr("β (s)"), beta_);
  form->addRow(QString(), pDelta_);
  form->addRow(tr("max element length (m)"), maxElement_);
  formLayout->addWidget(general);
  auto* legBox = new QGroupBox(tr("Legs (springs: a number, or 'rigid')"));
  legs_ = new QTableWidget(0, ColumnCount);
  legs_->setObjectName("legTable");
  QStringList headers;
  for (const char* h : kLegHeaders) headers << QString::fromUtf8(h);
  legs_->setHorizontalHeaderLabels(headers);
  legs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  (new QVBoxLayout(legBox))->addWidget(legs_);
  formLayout->addWidget(legBox, 1);
  error_ = new QLabel;
  error_->setObjectName("rigError");
  error_->setWordWrap(true);
  QPalette errorPalette = error_->palette();
  errorPalette.setColor(QPalette::WindowText, statusColour(StatusTone::Error));
  error_->setPalette(errorPalette);
  formLayout->addWidget(error_);
  split->addWidget(formSide);
  drawing_ = new PlotWidget;
  drawing_->setObjectName("rigDrawing");
  drawing_->setMinimumWidth(360);
  split->addWidget(drawing_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  layout->addWidget(split, 1);

  for (QLineEdit* e : {name_, hullMass_, hullInertia_, alpha_, beta_, maxElement_})
    connect(e, &QLineEdit::editingFinished, this, [this, e] {
      if (e->isModified()) commit(tr("Edit %1").arg(e->toolTip()));
      e->setModified(false);
    });
  connect(hullRigid_, &QCheckBox::toggled, this, [this] { commit(tr("Edit hull type")); });
  connect(pDelta_, &QCheckBox::toggled, this, [this] { commit(tr("Edit geometric stiffness")); });
  connect(damping_, &QComboBox::currentIndexChanged, this, [this] { commit(tr("Edit damping type")); });
  connect(legs_, &QTableWidget::cellChanged, this, [this](int r, int c) {
    commit(tr("Edit leg %1 %2").arg(r + 1).arg(QString::fromUtf8(kLegHeaders[c])));
  });
  connect(doc_, &SessionDocument::rigChanged, this, &RigPage::reload);
  connect(doc_, &SessionDocument::channelsChanged, this, &RigPage::updateDrawing);  // the sensor marks
  connect(doc_, &SessionDocument::sessionReplaced, this, &RigPage::reload);
  reload();
}

QString RigPage::errorText() const { return error_->text(); }

void RigPage::reload() {
  loading_ = true;
  const RigSpec& r = doc_->session().rig;
  name_->setText(QString::fromStdString(r.name));
  hullMass_->setText(fmt(r.hull.mass));
  hullInertia_->setText(fmt(r.hull.rotaryInertia));
  hullRigid_->setChecked(r.hull.rigid);
  damping_->setCurrentIndex(static_cast<int>(r.damping.type));
  alpha_->setText(fmt(r.damping.alpha));
  beta_->setText(fmt(r.damping.beta));
  pDelta_->setChecked(r.geometricStiffness);
  maxElement_->setText(fmt(r.maxElementLength));
  legs_->setRowCount(static_cast<int>(r.legs.size()));
  for (int i = 0; i < static_cast<int>(r.legs.size()); ++i) {
    const LegSpec& l = r.legs[i];
    const QStringList cells{QString::fromStdString(l.id), fmt(l.x), fmt(l.length), QString::number(l.multiplicity),
                            fmt(l.E), fmt(l.I), fmt(l.A), fmt(l.density), QString::fromStdString(l.support.name),
                            fmtOpt(l.support.kx), fmtOpt(l.support.ky), fmtOpt(l.support.kr), fmtOpt(l.joints.hullKr),
                            fmtOpt(l.joints.supportKr)};
    // Existing items are updated, not replaced: reload() can run inside the table's own
    // cellChanged signal (an edit that was accepted), where deleting the item is unsafe.
    for (int c = 0; c < ColumnCount; ++c) {
      if (QTableWidgetItem* it = legs_->item(i, c)) it->setText(cells[c]);
      else legs_->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
  }
  error_->clear();
  loading_ = false;
  updateDrawing();
}

RigSpec RigPage::readForm() const {
  RigSpec r = doc_->session().rig;  // keeps what the form does not show (masses, hydro, water)
  r.name = name_->text().toStdString();
  r.hull.mass = parse(hullMass_->text(), "rig.hull.mass");
  r.hull.rotaryInertia = parse(hullInertia_->text(), "rig.hull.rotary_inertia");
  r.hull.rigid = hullRigid_->isChecked();
  r.damping.type = static_cast<DampingSpec::Type>(damping_->currentIndex());
  r.damping.alpha = parse(alpha_->text(), "rig.damping.alpha");
  r.damping.beta = parse(beta_->text(), "rig.damping.beta");
  r.geometricStiffness = pDelta_->isChecked();
  r.maxElementLength = parse(maxElement_->text(), "rig.max_element_length");
  for (int i = 0; i < legs_->rowCount() && i < static_cast<int>(r.legs.size()); ++i) {
    LegSpec& l = r.legs[i];
    auto cell = [&](int c) { return legs_->item(i, c) ? legs_->item(i, c)->text() : QString(); };
    auto field = [&](int c) { return "rig.legs[" + std::to_string(i) + "]." + kLegFields[c]; };
    l.id = cell(Id).toStdString();
    l.x = parse(cell(X), field(X));
    l.length = parse(cell(Length), field(Length));
    const double m = parse(cell(Multiplicity), field(Multiplicity));
    if (m != static_cast<int>(m)) throw InputError(field(Multiplicity), "must be a whole number");
    l.multiplicity = static_cast<int>(m);
    l.E = parse(cell(E), field(E));
    l.I = parse(cell(I), field(I));
    l.A = parse(cell(A), field(A));
    l.density = parse(cell(Density), field(Density));
    l.support.name = cell(SupportName).toStdString();
    l.support.kx = parseOpt(cell(Kx), field(Kx));
    l.support.ky = parseOpt(cell(Ky), field(Ky));
    l.support.kr = parseOpt(cell(Kr), field(Kr));
    l.joints.hullKr = parseOpt(cell(HullKr), field(HullKr));
    l.joints.supportKr = parseOpt(cell(SupportKr), field(SupportKr));
  }
  return r;
}

void RigPage::commit(const QString& what) {
  if (loading_) return;
  try {
    const RigSpec r = readForm();
    validateRig(r);
    buildFrameModel(r);  // refuses what the model cannot assemble, before it becomes a step
    doc_->setRig(r, what);
  } catch (const std::exception& e) {
    // The form goes back to the rig as it is, so that one bad cell does not block the
    // next edit; the message stays until the next accepted edit.
    const QString message = tr("Not applied: %1").arg(QString::fromStdString(e.what()));
    reload();
    error_->setText(message);
  }
}

void RigPage::updateDrawing() {
  try {
    drawing_->setFigure(plot::makeRigFigure(doc_->session()));
  } catch (const std::exception& e) {
    // Sensors or the interface may not fit a new rig: draw the bare frame and say why.
    try {
      drawing_->setFigure(std::make_shared<plot::RigFigure>(buildFrameModel(doc_->session().rig)));
      error_->setText(tr("Sensors not drawn: %1").arg(QString::fromStdString(e.what())));
    } catch (const std::exception& e2) {
      drawing_->setFigure(nullptr);
      drawing_->setPlaceholder(QString::fromStdString(e2.what()));
    }
  }
}

}  // namespace spud::gui
