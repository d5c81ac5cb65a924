#include "app/gui/rig_edit_command.h"

#include "app/gui/session_document.h"

namespace spud::gui {

RigEditCommand::RigEditCommand(SessionDocument* doc, RigSpec before, RigSpec after, const QString& what)
    : doc_(doc), before_(std::move(before)), after_(std::move(after)) {
  setText(what);
}

void RigEditCommand::undo() { doc_->applyRig(before_); }
void RigEditCommand::redo() { doc_->applyRig(after_); }

bool RigEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const RigEditCommand*>(other);
  if (o->text() != text()) return false;
  after_ = o->after_;
  return true;
}

}  // namespace spud::gui
