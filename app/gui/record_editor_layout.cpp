#include "app/gui/record_editor_layout.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace spud::gui {

QLabel* layOutRecordEditor(QWidget* editor, QTableWidget* table, std::initializer_list<QPushButton*> buttons) {
  table->horizontalHeader()->setStretchLastSection(true);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  auto* status = new QLabel;
  status->setWordWrap(true);
  status->setTextFormat(Qt::PlainText);
  auto* row = new QHBoxLayout;
  for (QPushButton* b : buttons) row->addWidget(b);
  row->addStretch();
  auto* layout = new QVBoxLayout(editor);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(table, 1);
  layout->addLayout(row);
  layout->addWidget(status);
  return status;
}

}  // namespace spud::gui
