#include "app/gui/session_page.h"

#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/gui/channel_map_editor.h"
#include "app/gui/recent_sessions.h"
#include "app/gui/session_document.h"
#include "core/model/builtin_rigs.h"

namespace spud::gui {

SessionPage::SessionPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout;
  templates_ = new QComboBox;
  for (const std::string& n : builtinRigNames()) templates_->addItem(QString::fromStdString(n));
  templates_->setToolTip(tr("Built-in rig the new session starts from"));
  auto* newB = new QPushButton(tr("New from template"));
  auto* openB = new QPushButton(tr("Open…"));
  auto* saveB = new QPushButton(tr("Save"));
  auto* saveAsB = new QPushButton(tr("Save As…"));
  buttons->addWidget(templates_);
  buttons->addWidget(newB);
  buttons->addSpacing(20);
  buttons->addWidget(openB);
  buttons->addWidget(saveB);
  buttons->addWidget(saveAsB);
  buttons->addStretch();
  layout->addLayout(buttons);
  connect(newB, &QPushButton::clicked, this, [this] { emit newRequested(templates_->currentText()); });
  connect(openB, &QPushButton::clicked, this, [this] { emit openRequested({}); });
  connect(saveB, &QPushButton::clicked, this, &SessionPage::saveRequested);
  connect(saveAsB, &QPushButton::clicked, this, &SessionPage::saveAsRequested);

  auto* body = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  summary_ = new QLabel;
  summary_->setObjectName("sessionSummary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* sumBox = new QGroupBox(tr("Session"));
  (new QVBoxLayout(sumBox))->addWidget(summary_);
  left->addWidget(sumBox);
  channels_ = new ChannelMapEditor(doc_);
  auto* chBox = new QGroupBox(tr("Channel map"));
  (new QVBoxLayout(chBox))->addWidget(channels_);
  left->addWidget(chBox, 1);
  body->addLayout(left, 3);
  recent_ = new QListWidget;
  recent_->setObjectName("recentSessions");
  recent_->setToolTip(tr("Double-click to open"));
  auto* recBox = new QGroupBox(tr("Recent sessions"));
  (new QVBoxLayout(recBox))->addWidget(recent_);
  body->addWidget(recBox, 2);
  layout->addLayout(body, 1);
  connect(recent_, &QListWidget::itemActivated, this, [this](QListWidgetItem* it) { emit openRequested(it->text()); });
  refresh();
  refreshRecent();
}

void SessionPage::refreshRecent() {
  recent_->clear();
  recent_->addItems(recentSessions());
}

void SessionPage::refresh() {
  const Session& s = doc_->session();
  const QString folder = doc_->folder().isEmpty() ? tr("<i>not saved yet</i>") : doc_->folder().toHtmlEscaped();
  QString legs;
  for (const LegSpec& l : s.rig.legs)
    legs += QString("%1 (x = %2 m, L = %3 m, x%4) ").arg(QString::fromStdString(l.id)).arg(l.x).arg(l.length).arg(l.multiplicity);
  summary_->setText(
      QString("<b>%1</b><br>folder: %2<br>rig: %3 %4<br>legs: %5<br>hull: %6 kg, %7<br>"
              "static tests: %8 &nbsp; impact tests: %9 &nbsp; dynamic tests: %10<br>identification: %11")
          .arg(QString::fromStdString(s.name).toHtmlEscaped(), folder,
               QString::fromStdString(s.rig.name).toHtmlEscaped(), doc_->isModified() ? tr("(modified)") : QString(), legs)
          .arg(s.rig.hull.mass)
          .arg(s.rig.hull.rigid ? tr("rigid") : tr("beam"))
          .arg((s.staticTests.springsFile ? 1 : 0) + (s.staticTests.legsFile ? 1 : 0))
          .arg(s.impactTests.size())
          .arg(s.dynamicTests.size())
          .arg(s.identification ? QString("leg %1, interface %2 m, band %3-%4 Hz")
                                      .arg(s.identification->substructure.leg)
                                      .arg(s.identification->substructure.interfaceHeight)
                                      .arg(s.identification->bandLowHz)
                                      .arg(s.identification->bandHighHz)
                                : tr("none")));
}

}  // namespace spud::gui
