#pragma once
// One undoable edit of a part of the session (the rig, the channel map): the whole part
// before and after. A part is a few hundred bytes, so snapshots are simpler and safer than
// field-wise inverse operations. Consecutive edits with the same text ("Edit hull mass")
// merge into one step.
#include <QUndoCommand>
#include <functional>
#include <utility>

namespace spud::gui {

template <class Part, int MergeId>
class SnapshotEditCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const Part&)>;
  SnapshotEditCommand(Apply apply, Part before, Part after, const QString& what)
      : apply_(std::move(apply)), before_(std::move(before)), after_(std::move(after)) {
    setText(what);
  }
  void undo() override { apply_(before_); }
  void redo() override { apply_(after_); }
  int id() const override { return MergeId; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const SnapshotEditCommand*>(other);  // same id: same type
    if (o->text() != text()) return false;
    after_ = o->after_;
    return true;
  }

 private:
  Apply apply_;
  Part before_, after_;
};

}  // namespace spud::gui
