#pragma once
// The layout the session's record editors share (shaker records, hammer records): the
// table, a row of buttons under it and a status line that says what the last change did
// or why it was refused.
#include <initializer_list>

class QLabel;
class QPushButton;
class QTableWidget;
class QWidget;

namespace spud::gui {

// Lays out `table`, `buttons` and a new status line on `editor`; returns the status line.
QLabel* layOutRecordEditor(QWidget* editor, QTableWidget* table, std::initializer_list<QPushButton*> buttons);

}  // namespace spud::gui
