#pragma once
// The session the window edits: the spud::Session, where it lives, whether it has
// unsaved edits, and the undo stack of its edits. Pages read it and change it only
// through setRig() (undoable) so that every edit can be undone and marks the document
// modified.
#include <QObject>
#include <QString>
#include <QUndoStack>

#include "core/session/session.h"

namespace spud::gui {

class SessionDocument : public QObject {
  Q_OBJECT
 public:
  explicit SessionDocument(QObject* parent = nullptr);

  const Session& session() const { return session_; }
  QString folder() const;          // empty for a new, never saved session
  bool isModified() const { return !undo_.isClean() || modifiedOutsideUndo_; }
  QUndoStack* undoStack() { return &undo_; }

  // Reads a session folder or session.json (spud::InputError naming file and field).
  void open(const QString& folderOrManifest);
  // A new unsaved session from a built-in template (builtinRigNames()).
  void newFromTemplate(const std::string& builtinName);
  // Writes session.json atomically into the current folder / a new one.
  void save();
  void saveAs(const QString& folder);

  // Replaces the rig through an undoable command named `what` ("Edit hull mass").
  void setRig(const RigSpec& rig, const QString& what);
  // Applies without recording (used by the undo command itself).
  void applyRig(const RigSpec& rig);

 signals:
  void sessionReplaced();   // open / new: every page reloads
  void rigChanged();        // rig edited, undone or redone
  void modifiedChanged(bool modified);
  void saved(const QString& folder);

 private:
  Session session_;
  QUndoStack undo_;
  bool modifiedOutsideUndo_ = false;
};

}  // namespace spud::gui
