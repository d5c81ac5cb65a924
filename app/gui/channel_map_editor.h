#pragma once
// The session's channel map as an editable table (scope channel -> quantity, location,
// sensitivity and unit, sign, delay), with the Table 5.5 sensor library to fill in a
// sensor's sensitivity. Every accepted change is one undo step of the document; a change
// the session file would refuse (unknown quantity or unit, a location off the rig, a
// duplicate name, a zero sensitivity) is not applied and the core's message names the
// field (channels[i].field).
#include <QWidget>
#include <vector>

#include "acquisition/conditioning/sensor_library.h"
#include "core/session/session.h"

class QComboBox;
class QLabel;
class QTableWidget;

namespace spud::gui {

class SessionDocument;

class ChannelMapEditor : public QWidget {
  Q_OBJECT
 public:
  enum Column { Channel, Quantity, Location, Height, Sensitivity, Unit, Sign, Delay, Columns };

  explicit ChannelMapEditor(SessionDocument* doc, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  QString statusText() const;

  // What a user does, also for the tests; each returns whether the change was applied.
  bool editCell(int row, Column column, const QString& text);
  bool addChannel();
  bool removeChannel(int row);
  bool useSensor(int row, const QString& sensorId);

 private:
  void reload();
  bool apply(const std::vector<ChannelSpec>& channels, const QString& what);
  void onItemChanged(int row, int column);

  SessionDocument* doc_;
  QTableWidget* table_;
  QComboBox* sensors_;
  QLabel* status_;
  std::vector<acq::SensorSpec> library_;
  bool loading_ = false;
};

}  // namespace spud::gui
