#pragma once
// The session the window edits: the spud::Session, where it lives, whether it has
// unsaved edits, and the undo stack of its edits. Pages read it and change it only
// through its set...() calls (rig, channels, identification, shaker and hammer records,
// picked peaks; each undoable) so that every edit can be undone and marks the document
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
  // Edits made here and not saved: what an autosave must keep (a new, never edited
  // session from a template is modified but holds nothing worth recovering).
  bool hasUnsavedEdits() const { return !undo_.isClean() || recovered_; }
  // Replaces the session with one recovered from an autosave: `manifest` as
  // sessionToJson wrote it, living in `folder` (empty: never saved). The document is
  // modified until saved. Throws InputError naming `source` for a manifest it cannot read.
  void openRecovered(const nlohmann::json& manifest, const QString& folder, const std::string& source);

  // Replaces the rig through an undoable command named `what` ("Edit hull mass").
  void setRig(const RigSpec& rig, const QString& what);
  // Replaces the channel map through an undoable command (validate it first:
  // validateChannelMap and the unit parser).
  void setChannels(const std::vector<ChannelSpec>& channels, const QString& what);
  // Replaces the identification settings (unknowns, bounds, band) undoably; validate first
  // (validateIdentification, ident::validateUnknowns). Only for a session that has them.
  void setIdentification(const IdentificationSpec& id, const QString& what);
  // Replaces the shaker records (label, scope record, drive WAV) undoably; validate first
  // (validateDynamicTests).
  void setDynamicTests(const std::vector<DynamicTestSpec>& tests, const QString& what);
  // Replaces the hammer records (record, response channels) undoably; validate first
  // (validateImpactTests).
  void setImpactTests(const std::vector<ImpactTestSpec>& tests, const QString& what);
  // Sets the impact analysis' picked peaks (Hz; empty: automatic) undoably.
  void setImpactPeakHints(const std::vector<double>& hintsHz, const QString& what);
  // Apply without recording (used by the undo commands themselves).
  void applyRig(const RigSpec& rig);
  void applyChannels(const std::vector<ChannelSpec>& channels);
  void applyIdentification(const IdentificationSpec& id);
  void applyDynamicTests(const std::vector<DynamicTestSpec>& tests);
  void applyImpactTests(const std::vector<ImpactTestSpec>& tests);
  void applyImpactPeakHints(const std::vector<double>& hintsHz);

 signals:
  void sessionReplaced();   // open / new: every page reloads
  void rigChanged();        // rig edited, undone or redone
  void channelsChanged();   // channel map edited, undone or redone
  void identificationChanged();  // unknowns, bounds or band edited, undone or redone
  void dynamicTestsChanged();    // shaker records added, removed, relabelled or re-paired
  void impactTestsChanged();     // hammer records added, removed or their channels changed
  void impactPeaksChanged();     // impact peaks picked by hand, or back to automatic
  void modifiedChanged(bool modified);
  void saved(const QString& folder);

 private:
  Session session_;
  QUndoStack undo_;
  bool modifiedOutsideUndo_ = false;
  bool recovered_ = false;
};

}  // namespace spud::gui
