#include "app/gui/channel_map_editor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>

#include "acquisition/sensor_units.h"
#include "app/gui/session_document.h"
#include "core/util/error.h"

namespace spud::gui {
namespace {

const QStringList kQuantities{"force",        "acceleration_x",       "acceleration_y", "angular_velocity",
                              "angular_acceleration", "displacement_x", "voltage"};
const QStringList kUnits{"V/N", "mV/N", "mV/g", "V/(m/s^2)", "mV/(rad/s)", "V/(rad/s)", "mV/(rad/s^2)", "V/m", "mV/mm", "V/V"};

// Offers a fixed list in a column (still typed as text: the check is the session's).
class ChoiceDelegate : public QStyledItemDelegate {
 public:
  ChoiceDelegate(std::function<QStringList(int column)> choices, QObject* parent)
      : QStyledItemDelegate(parent), choices_(std::move(choices)) {}
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& o, const QModelIndex& i) const override {
    const QStringList c = choices_(i.column());
    if (c.isEmpty()) return QStyledItemDelegate::createEditor(parent, o, i);
    auto* box = new QComboBox(parent);
    box->addItems(c);
    return box;
  }
  void setEditorData(QWidget* editor, const QModelIndex& i) const override {
    if (auto* box = qobject_cast<QComboBox*>(editor)) box->setCurrentText(i.data().toString());
    else QStyledItemDelegate::setEditorData(editor, i);
  }
  void setModelData(QWidget* editor, QAbstractItemModel* m, const QModelIndex& i) const override {
    if (auto* box = qobject_cast<QComboBox*>(editor)) m->setData(i, box->currentText());
    else QStyledItemDelegate::setModelData(editor, m, i);
  }

 private:
  std::function<QStringList(int)> choices_;
};

double number(const QString& text, const std::string& field) {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok) throw InputError(field, "expected a number, got '" + text.toStdString() + "'");
  return v;
}

QString legName(const RigSpec& rig, int leg) { return QString::fromStdString(rig.legs[static_cast<size_t>(leg)].id); }

}  // namespace

ChannelMapEditor::ChannelMapEditor(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  table_ = new QTableWidget(0, Columns);
  table_->setObjectName("channelTable");
  table_->setHorizontalHeaderLabels({tr("Channel"), tr("Quantity"), tr("Location"), tr("Height (m)"), tr("Sensitivity"),
                                     tr("Unit"), tr("Sign"), tr("Delay (s)")});
  table_->horizontalHeaderItem(Location)->setToolTip(tr("hull, or the leg the sensor is on"));
  table_->horizontalHeaderItem(Height)->setToolTip(tr("Height above the leg's support pivot, m"));
  table_->horizontalHeaderItem(Sensitivity)->setToolTip(tr("In the unit of the next column (g = 9.80665 m/s²)"));
  table_->horizontalHeaderItem(Sign)->setToolTip(tr("-1 for a sensor mounted backwards"));
  table_->horizontalHeaderItem(Delay)->setToolTip(tr("Known delay of the channel, s"));
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setItemDelegate(new ChoiceDelegate(
      [this](int column) {
        if (column == Quantity) return kQuantities;
        if (column == Unit) return kUnits;
        if (column != Location) return QStringList();
        QStringList l{"hull"};
        for (const LegSpec& leg : doc_->session().rig.legs) l << QString::fromStdString(leg.id);
        return l;
      },
      table_));
  auto* add = new QPushButton(tr("Add channel"));
  auto* remove = new QPushButton(tr("Remove channel"));
  sensors_ = new QComboBox;
  sensors_->setToolTip(tr("Sensor library (thesis Table 5.5): its sensitivity and unit for the selected channel"));
  auto* use = new QPushButton(tr("Use sensor"));
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setTextFormat(Qt::PlainText);
  try {
    library_ = acq::loadSensorLibrary(std::string(SPUDLAB_RESOURCE_DIR) + "/sensors/table-5-5.json");
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
  }
  for (const acq::SensorSpec& s : library_)
    sensors_->addItem(QString("%1 %2 (%3)").arg(QString::fromStdString(s.model), QString::fromStdString(s.axis),
                                                s.sensitivity ? QString("%1 %2").arg(*s.sensitivity).arg(QString::fromStdString(s.unit))
                                                              : tr("sensitivity from its certificate")),
                      QString::fromStdString(s.id));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add);
  buttons->addWidget(remove);
  buttons->addStretch();
  buttons->addWidget(sensors_);
  buttons->addWidget(use);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addWidget(status_);

  connect(table_, &QTableWidget::cellChanged, this, &ChannelMapEditor::onItemChanged);
  connect(add, &QPushButton::clicked, this, &ChannelMapEditor::addChannel);
  connect(remove, &QPushButton::clicked, this, [this] { removeChannel(table_->currentRow()); });
  connect(use, &QPushButton::clicked, this, [this] { useSensor(table_->currentRow(), sensors_->currentData().toString()); });
  connect(doc_, &SessionDocument::channelsChanged, this, &ChannelMapEditor::reload);
  connect(doc_, &SessionDocument::sessionReplaced, this, &ChannelMapEditor::reload);
  connect(doc_, &SessionDocument::rigChanged, this, &ChannelMapEditor::reload);  // leg names
  reload();
}

QString ChannelMapEditor::statusText() const { return status_->text(); }

void ChannelMapEditor::reload() {
  loading_ = true;
  const Session& s = doc_->session();
  table_->setRowCount(static_cast<int>(s.channels.size()));
  for (int i = 0; i < table_->rowCount(); ++i) {
    const ChannelSpec& c = s.channels[static_cast<size_t>(i)];
    const bool onRig = !c.at.isHull() && c.at.leg < static_cast<int>(s.rig.legs.size());
    const QStringList cells{QString::fromStdString(c.channel),
                            QString::fromStdString(c.quantity),
                            c.at.isHull() ? QString("hull") : onRig ? legName(s.rig, c.at.leg) : QString::number(c.at.leg),
                            c.at.isHull() ? QString() : QString::number(c.at.height, 'g', 6),
                            QString::number(c.sensitivity, 'g', 8),
                            QString::fromStdString(c.unit),
                            QString::number(c.sign),
                            QString::number(c.delay, 'g', 6)};
    // Items are updated in place: this runs inside the table's own cellChanged, where
    // replacing the item that emitted it would delete it under Qt's feet.
    for (int k = 0; k < Columns; ++k) {
      if (QTableWidgetItem* item = table_->item(i, k)) item->setText(cells[k]);
      else table_->setItem(i, k, new QTableWidgetItem(cells[k]));
    }
  }
  table_->resizeColumnsToContents();
  loading_ = false;
}

bool ChannelMapEditor::apply(const std::vector<ChannelSpec>& channels, const QString& what) {
  try {
    for (size_t i = 0; i < channels.size(); ++i) {
      std::string field = "channels[";
      field += std::to_string(i);
      field += "].unit";
      acq::parseSensitivityUnit(channels[i].unit, field);
    }
    validateChannelMap(channels, doc_->session().rig);
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    reload();  // the table shows the map as it is
    return false;
  }
  status_->setText(what);
  doc_->setChannels(channels, what);
  return true;
}

void ChannelMapEditor::onItemChanged(int row, int column) {
  if (loading_) return;
  const Session& s = doc_->session();
  std::vector<ChannelSpec> c = s.channels;
  if (row < 0 || row >= static_cast<int>(c.size())) return;
  ChannelSpec& ch = c[static_cast<size_t>(row)];
  const QString text = table_->item(row, column)->text().trimmed();
  std::string field = "channels[";
  field += std::to_string(row);
  field += "]";
  try {
    switch (column) {
      case Channel: ch.channel = text.toStdString(); break;
      case Quantity: ch.quantity = text.toStdString(); break;
      case Location:
        if (text == "hull") {
          ch.at = spud::Location::hull();
        } else {
          int leg = -1;
          for (size_t k = 0; k < s.rig.legs.size(); ++k)
            if (QString::fromStdString(s.rig.legs[k].id) == text) leg = static_cast<int>(k);
          if (leg < 0) throw InputError(field + ".at", "no leg '" + text.toStdString() + "' on the rig (hull or a leg id)");
          ch.at = spud::Location::onLeg(leg, ch.at.isHull() ? 0.0 : ch.at.height);
        }
        break;
      case Height:
        if (ch.at.isHull()) throw InputError(field + ".at", "a hull sensor has no height; choose a leg first");
        ch.at.height = number(text, field + ".at.height");
        break;
      case Sensitivity: ch.sensitivity = number(text, field + ".sensitivity"); break;
      case Unit: ch.unit = text.toStdString(); break;
      case Sign: ch.sign = number(text, field + ".sign"); break;
      case Delay: ch.delay = number(text, field + ".delay"); break;
      default: return;
    }
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    reload();
    return;
  }
  apply(c, tr("Edit channel %1: %2").arg(QString::fromStdString(s.channels[static_cast<size_t>(row)].channel),
                                         table_->horizontalHeaderItem(column)->text()));
}

bool ChannelMapEditor::editCell(int row, Column column, const QString& text) {
  if (row < 0 || row >= table_->rowCount()) return false;
  const std::vector<ChannelSpec> before = doc_->session().channels;
  table_->item(row, column)->setText(text);  // cellChanged -> onItemChanged
  // Applied when the map changed: compared as the session file would hold it.
  auto asJson = [](const std::vector<ChannelSpec>& c) {
    nlohmann::json j = nlohmann::json::array();
    for (const ChannelSpec& x : c) j.push_back(channelToJson(x));
    return j;
  };
  return asJson(before) != asJson(doc_->session().channels);
}

bool ChannelMapEditor::addChannel() {
  std::vector<ChannelSpec> c = doc_->session().channels;
  ChannelSpec ch;
  for (int n = 1;; ++n) {
    ch.channel = "CH" + std::to_string(n);
    if (std::none_of(c.begin(), c.end(), [&](const ChannelSpec& o) { return o.channel == ch.channel; })) break;
  }
  ch.quantity = "acceleration_x";
  ch.at = spud::Location::hull();
  ch.sensitivity = 1.0;
  ch.unit = "V/(m/s^2)";
  c.push_back(ch);
  return apply(c, tr("Add channel %1").arg(QString::fromStdString(ch.channel)));
}

bool ChannelMapEditor::removeChannel(int row) {
  std::vector<ChannelSpec> c = doc_->session().channels;
  if (row < 0 || row >= static_cast<int>(c.size())) {
    status_->setText(tr("Select the channel to remove."));
    return false;
  }
  const QString name = QString::fromStdString(c[static_cast<size_t>(row)].channel);
  c.erase(c.begin() + row);
  return apply(c, tr("Remove channel %1").arg(name));
}

bool ChannelMapEditor::useSensor(int row, const QString& sensorId) {
  std::vector<ChannelSpec> c = doc_->session().channels;
  const auto s = std::find_if(library_.begin(), library_.end(), [&](const acq::SensorSpec& x) { return QString::fromStdString(x.id) == sensorId; });
  if (row < 0 || row >= static_cast<int>(c.size()) || s == library_.end()) {
    status_->setText(tr("Select a channel and a sensor."));
    return false;
  }
  if (!s->sensitivity) {
    status_->setText(tr("The library has no calibrated sensitivity for %1: enter the one on its certificate.").arg(QString::fromStdString(s->model)));
    return false;
  }
  ChannelSpec& ch = c[static_cast<size_t>(row)];
  ch.sensitivity = *s->sensitivity;
  ch.unit = s->unit;
  return apply(c, tr("Use sensor %1 for %2").arg(QString::fromStdString(s->model), QString::fromStdString(ch.channel)));
}

}  // namespace spud::gui
