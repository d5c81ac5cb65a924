#pragma once
// Rig editor: the session's rig block as a form (rig-level fields and a table of legs)
// beside the live drawing of the frame. Every accepted edit is one undoable step; a value
// the model cannot use is refused with the message naming the field, and the rig stays
// as it was. The built-in rigs are offered as templates.
#include <QWidget>

#include "core/model/rig.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace spud::gui {

class PlotWidget;
class SessionDocument;

class RigPage : public QWidget {
  Q_OBJECT
 public:
  RigPage(SessionDocument* doc, QWidget* parent = nullptr);
  void reload();                           // form and drawing from the document
  QString errorText() const;               // the last refusal ("" when the form is valid)
  PlotWidget* drawing() const { return drawing_; }
  QTableWidget* legTable() const { return legs_; }

 private:
  void commit(const QString& what);
  RigSpec readForm() const;                // throws spud::InputError naming the field
  void updateDrawing();

  SessionDocument* doc_;
  bool loading_ = false;
  QLineEdit *name_, *hullMass_, *hullInertia_, *alpha_, *beta_, *maxElement_;
  QCheckBox *hullRigid_, *pDelta_;
  QComboBox *damping_, *templates_;
  QTableWidget* legs_;
  QLabel* error_;
  PlotWidget* drawing_;
};

}  // namespace spud::gui
