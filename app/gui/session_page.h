#pragma once
// Session page: what the open session holds (name, folder, rig, channel map, tests),
// New from a template, Open, Save, Save As, and the recent sessions.
#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;

namespace spud::gui {

class ChannelMapEditor;
class SessionDocument;

class SessionPage : public QWidget {
  Q_OBJECT
 public:
  SessionPage(SessionDocument* doc, QWidget* parent = nullptr);
  void refresh();
  void refreshRecent();
  ChannelMapEditor* channelMap() const { return channels_; }

 signals:
  void newRequested(const QString& templateName);
  void openRequested(const QString& folder);  // empty: ask with a dialog
  void saveRequested();
  void saveAsRequested();

 private:
  SessionDocument* doc_;
  QLabel* summary_;
  ChannelMapEditor* channels_;
  QListWidget* recent_;
  QComboBox* templates_;
};

}  // namespace spud::gui
