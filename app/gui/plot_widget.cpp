#include "app/gui/plot_widget.h"

#include <QMouseEvent>
#include <QPainter>

namespace spud::gui {

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 180);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void PlotWidget::setFigure(plot::FigurePtr figure) {
  figure_ = std::move(figure);
  update();
}

void PlotWidget::setPlaceholder(const QString& text) {
  placeholder_ = text;
  update();
}

QSize PlotWidget::sizeHint() const { return figure_ ? figure_->preferredSize() : QSize(600, 400); }

void PlotWidget::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) emit clicked(e->position());
  QWidget::mousePressEvent(e);
}

void PlotWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) emit released(e->position());
  QWidget::mouseReleaseEvent(e);
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (figure_) {
    figure_->draw(p, QRectF(rect()));
    return;
  }
  p.setPen(QColor(110, 110, 110));
  p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
}

}  // namespace spud::gui
