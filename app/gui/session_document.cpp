#include "app/gui/session_document.h"

#include <QDir>

#include "app/gui/snapshot_edit_command.h"
#include "calibration/impact/session_peak_hints.h"
#include "core/model/builtin_rigs.h"
#include "core/util/error.h"

namespace spud::gui {

SessionDocument::SessionDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool) { emit modifiedChanged(isModified()); });
}

QString SessionDocument::folder() const { return QString::fromStdString(session_.folder.string()); }

void SessionDocument::open(const QString& folderOrManifest) {
  Session s = readSession(folderOrManifest.toStdString());
  session_ = std::move(s);
  undo_.clear();
  modifiedOutsideUndo_ = false;
  recovered_ = false;
  emit sessionReplaced();
  emit modifiedChanged(false);
}

void SessionDocument::openRecovered(const nlohmann::json& manifest, const QString& folder, const std::string& source) {
  Session s = parseSession(manifest, source);
  if (!folder.isEmpty()) s.folder = QDir::cleanPath(folder).toStdString();
  session_ = std::move(s);
  undo_.clear();
  modifiedOutsideUndo_ = true;
  recovered_ = true;
  emit sessionReplaced();
  emit modifiedChanged(true);
}

void SessionDocument::newFromTemplate(const std::string& builtinName) {
  session_ = builtinSession(builtinName);
  session_.folder.clear();
  undo_.clear();
  modifiedOutsideUndo_ = true;  // never saved
  recovered_ = false;
  emit sessionReplaced();
  emit modifiedChanged(true);
}

void SessionDocument::save() {
  if (session_.folder.empty()) throw Error("this session has no folder yet: use Save As");
  writeSession(session_, session_.folder);
  undo_.setClean();
  modifiedOutsideUndo_ = false;
  recovered_ = false;
  emit saved(folder());
  emit modifiedChanged(false);
}

void SessionDocument::saveAs(const QString& folder) {
  const std::filesystem::path f = QDir::cleanPath(folder).toStdString();
  writeSession(session_, f);
  session_.folder = f;
  // The manifest as written becomes the base of the next read-modify-write.
  session_ = readSession(f);
  undo_.setClean();
  modifiedOutsideUndo_ = false;
  recovered_ = false;
  emit saved(this->folder());
  emit modifiedChanged(false);
}

void SessionDocument::setRig(const RigSpec& rig, const QString& what) {
  undo_.push(new SnapshotEditCommand<RigSpec, 1>([this](const RigSpec& r) { applyRig(r); }, session_.rig, rig, what));
}

void SessionDocument::setChannels(const std::vector<ChannelSpec>& channels, const QString& what) {
  undo_.push(new SnapshotEditCommand<std::vector<ChannelSpec>, 2>(
      [this](const std::vector<ChannelSpec>& c) { applyChannels(c); }, session_.channels, channels, what));
}

void SessionDocument::setIdentification(const IdentificationSpec& id, const QString& what) {
  if (!session_.identification) return;  // nothing to edit: the block is made in the file
  undo_.push(new SnapshotEditCommand<IdentificationSpec, 3>([this](const IdentificationSpec& x) { applyIdentification(x); },
                                                            *session_.identification, id, what));
}

void SessionDocument::applyIdentification(const IdentificationSpec& id) {
  session_.identification = id;
  emit identificationChanged();
}

void SessionDocument::setDynamicTests(const std::vector<DynamicTestSpec>& tests, const QString& what) {
  undo_.push(new SnapshotEditCommand<std::vector<DynamicTestSpec>, 4>(
      [this](const std::vector<DynamicTestSpec>& t) { applyDynamicTests(t); }, session_.dynamicTests, tests, what));
}

void SessionDocument::applyDynamicTests(const std::vector<DynamicTestSpec>& tests) {
  session_.dynamicTests = tests;
  emit dynamicTestsChanged();
}

void SessionDocument::setImpactTests(const std::vector<ImpactTestSpec>& tests, const QString& what) {
  undo_.push(new SnapshotEditCommand<std::vector<ImpactTestSpec>, 6>(
      [this](const std::vector<ImpactTestSpec>& t) { applyImpactTests(t); }, session_.impactTests, tests, what));
}

void SessionDocument::applyImpactTests(const std::vector<ImpactTestSpec>& tests) {
  session_.impactTests = tests;
  emit impactTestsChanged();
}

void SessionDocument::setImpactPeakHints(const std::vector<double>& hintsHz, const QString& what) {
  undo_.push(new SnapshotEditCommand<std::vector<double>, 5>([this](const std::vector<double>& h) { applyImpactPeakHints(h); },
                                                             cal::sessionPeakHints(session_), hintsHz, what));
}

void SessionDocument::applyImpactPeakHints(const std::vector<double>& hintsHz) {
  cal::setSessionPeakHints(session_, hintsHz);
  emit impactPeaksChanged();
}

void SessionDocument::applyChannels(const std::vector<ChannelSpec>& channels) {
  session_.channels = channels;
  emit channelsChanged();
}

void SessionDocument::applyRig(const RigSpec& rig) {
  session_.rig = rig;
  emit rigChanged();
}

}  // namespace spud::gui
