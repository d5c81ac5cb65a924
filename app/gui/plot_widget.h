#pragma once
// A widget that paints a spud::plot::Figure: the very object the CLI and the tests
// render to PNG, so the window shows exactly those pictures. Shows `placeholder` text
// when no figure is set.
#include <QString>
#include <QWidget>

#include "app/plot/figure.h"

namespace spud::gui {

class PlotWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PlotWidget(QWidget* parent = nullptr);
  void setFigure(plot::FigurePtr figure);
  void setPlaceholder(const QString& text);
  plot::FigurePtr figure() const { return figure_; }
  QSize sizeHint() const override;

 signals:
  void clicked(const QPointF& position);   // left button pressed, widget coordinates
  void released(const QPointF& position);  // left button released (a drag ends here)

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;

 private:
  plot::FigurePtr figure_;
  QString placeholder_;
};

}  // namespace spud::gui
