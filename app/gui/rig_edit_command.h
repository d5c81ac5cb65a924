#pragma once
// One undoable edit of the rig: the whole rig before and after (a rig is a few hundred
// bytes, so snapshots are simpler and safer than field-wise inverse operations).
// Consecutive edits of the same field merge into one step.
#include <QUndoCommand>

#include "core/model/rig.h"

namespace spud::gui {

class SessionDocument;

class RigEditCommand : public QUndoCommand {
 public:
  RigEditCommand(SessionDocument* doc, RigSpec before, RigSpec after, const QString& what);
  void undo() override;
  void redo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SessionDocument* doc_;
  RigSpec before_, after_;
};

}  // namespace spud::gui
