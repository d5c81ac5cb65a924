#include "app/plot/rig_figure.h"

#include <QFontMetricsF>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "app/plot/figure_grid.h"
#include "app/plot/plot_frame.h"
#include "app/plot/plot_style.h"
#include "core/session/session_model.h"
#include "core/analysis/modal.h"

namespace spud::plot {

namespace {

QString num(double v, int digits = 3) { return QString::number(v, 'g', digits); }

QString quantityShort(const std::string& q) {
  if (q == "acceleration_x") return "a_x";
  if (q == "acceleration_y") return "a_y";
  if (q == "angular_velocity") return "ω";
  if (q == "angular_acceleration") return "α";
  if (q == "force") return "F";
  return QString::fromStdString(q);
}

// Rotational spring symbol: a small spiral around c.
void drawSpiral(QPainter& p, QPointF c, double r) {
  QPainterPath path;
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    const double t = i / double(n), a = t * 2.5 * std::numbers::pi, rr = r * (0.25 + 0.75 * t);
    const QPointF q(c.x() + rr * std::cos(a), c.y() - rr * std::sin(a));
    if (i == 0) path.moveTo(q);
    else path.lineTo(q);
  }
  p.drawPath(path);
}

}  // namespace

RigFigure::RigFigure(FrameModel model, std::vector<ChannelSpec> sensors, std::optional<SubstructureSpec> interface,
                     QString title)
    : model_(std::move(model)), sensors_(std::move(sensors)), interface_(interface), title_(std::move(title)) {}

void RigFigure::setModeShape(const Eigen::VectorXd& phi, const QString& label) {
  shape_ = phi;
  title_ = label;
}

void RigFigure::draw(QPainter& p, const QRectF& area) const {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const RigSpec& rig = model_.rig();
  const auto& nodes = model_.nodes();
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymax = 0.0;
  for (const FrameNode& n : nodes) xmin = std::min(xmin, n.x), xmax = std::max(xmax, n.x), ymax = std::max(ymax, n.y);
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1;
  const double height = std::max(ymax, 1e-6);
  const double hullHalfW = std::max(0.12 * (xmax - xmin), 0.08 * height);
  const double hullH = 0.05 * height;
  // Data box: frame plus the hull overhang, supports below y = 0, labels on the right.
  double bx0 = xmin - hullHalfW - 0.05 * height, bx1 = xmax + hullHalfW + (labels_ ? 0.45 : 0.08) * height;
  double by0 = -0.12 * height, by1 = ymax + hullH + 0.06 * height;

  // Displacements of the mode shape.
  std::vector<QPointF> disp(nodes.size(), QPointF(0, 0));
  if (shape_) {
    double maxd = 0, sign = 1, maxU = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double u = model_.selector(static_cast<int>(i), Component::U).dot(*shape_);
      const double v = model_.selector(static_cast<int>(i), Component::V).dot(*shape_);
      disp[i] = QPointF(u, v);
      maxd = std::max(maxd, std::hypot(u, v));
      if (std::abs(u) > std::abs(maxU)) maxU = u;
    }
    if (maxU < 0) sign = -1;
    const double s = maxd > 0 ? sign * 0.12 * height / maxd : 0.0;
    for (QPointF& d : disp) d *= s;
    bx0 -= 0.13 * height;
    bx1 += 0.13 * height;
  }

  const FrameText text{title_, {}, "x (m)", "height (m)"};
  std::vector<Tick> ytk = linearTicks(by0, by1, 8);
  std::vector<QString> yl;
  for (const Tick& t : ytk) yl.push_back(t.label);
  QRectF plot = plotRect(p, area, text, yl);
  // Equal scales, and room in pixels for the labels left of the legs (lumped masses,
  // interface) and for the support lines under the ground: widen the data box until the
  // margins fit (three passes settle it).
  const QFontMetricsF lfm(labelFont());
  double leftNeed = 0;
  if (labels_ && !shape_) {
    for (const LumpedMass& m : rig.lumpedMasses)
      leftNeed = std::max(leftNeed, lfm.horizontalAdvance(QString("%1 %2 kg").arg(QString::fromStdString(m.label)).arg(num(m.mass))));
    if (interface_) leftNeed = std::max(leftNeed, lfm.horizontalAdvance(QString("interface %1 m").arg(num(interface_->interfaceHeight))));
    leftNeed += 40;
  }
  const double bottomNeed = labels_ ? (rig.legs.size() + 1) * lfm.height() + 12 : 0;
  const double baseX0 = bx0, baseY0 = by0, baseX1 = bx1, baseY1 = by1;
  double extraLeft = 0, extraBottom = 0;
  for (int pass = 0; pass < 3; ++pass) {
    bx0 = baseX0 - extraLeft, bx1 = baseX1, by0 = baseY0 - extraBottom, by1 = baseY1;
    const double sx = plot.width() / (bx1 - bx0), sy = plot.height() / (by1 - by0);
    if (sx > sy) {
      const double w = plot.width() / sy, c = (bx0 + bx1) / 2;
      bx0 = c - w / 2, bx1 = c + w / 2;
    } else {
      const double h = plot.height() / sx, c = (by0 + by1) / 2;
      by0 = c - h / 2, by1 = c + h / 2;
    }
    const double scale = plot.width() / (bx1 - bx0);  // px per m, both axes
    const double haveLeft = (xmin - bx0) * scale, haveBottom = (0.0 - by0) * scale - 0.045 * height * scale;
    bool ok = true;
    if (haveLeft < leftNeed) extraLeft += (leftNeed - haveLeft) / scale * 1.05, ok = false;
    if (haveBottom < bottomNeed) extraBottom += (bottomNeed - haveBottom) / scale * 1.05, ok = false;
    if (ok) break;
  }
  drawFrame(p, area, plot, text);
  const AxisMap xm(bx0, bx1, plot.left(), plot.right(), false);
  const AxisMap ym(by0, by1, plot.bottom(), plot.top(), false);
  drawXTicks(p, plot, xm, linearTicks(bx0, bx1, std::max(2, int(plot.width() / 90))), true);
  drawYTicks(p, plot, ym, linearTicks(by0, by1, std::max(2, int(plot.height() / 45))), true);
  const double pxPerM = plot.height() / (by1 - by0);
  auto P = [&](double x, double y) { return QPointF(xm(x), ym(y)); };
  auto nodePt = [&](int i, bool deformed) {
    const FrameNode& n = nodes[i];
    QPointF q(n.x, n.y);
    if (deformed) q += disp[i];
    return P(q.x(), q.y());
  };

  p.setClipRect(plot);
  QFont small = labelFont();
  p.setFont(small);
  const QFontMetricsF lf(small);

  // Ground and supports.
  p.setPen(QPen(axisColour(), 1.2));
  const double groundY = ym(0) + 0.045 * height * pxPerM;
  p.drawLine(QPointF(xm(xmin - hullHalfW), groundY), QPointF(xm(xmax + hullHalfW), groundY));
  for (double x = xm(xmin - hullHalfW); x < xm(xmax + hullHalfW); x += 8)
    p.drawLine(QPointF(x, groundY), QPointF(x - 6, groundY + 6));

  auto drawFrameLines = [&](bool deformed, const QColor& legCol, double width) {
    for (const FrameElement& e : model_.elements()) {
      if (e.leg < 0) continue;
      p.setPen(QPen(legCol.isValid() ? legCol : seriesColour(e.leg), width, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(nodePt(e.node1, deformed), nodePt(e.node2, deformed));
    }
    // Hull: a bar through the leg tops and the hull node.
    std::vector<int> top;
    for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
      if (nodes[i].leg < 0 || std::abs(nodes[i].height - rig.legs[nodes[i].leg].length) < 1e-9) top.push_back(i);
    std::sort(top.begin(), top.end(), [&](int a, int b) { return nodes[a].x < nodes[b].x; });
    if (top.empty()) return;
    const int hn = model_.hullNode();
    // Rigid hull: the bar turns with the hull's rotation, so extend it along the line
    // through the outermost tops.
    QPointF a = nodePt(top.front(), deformed), b = nodePt(top.back(), deformed);
    QPointF dir = b - a;
    double len = std::hypot(dir.x(), dir.y());
    if (len < 1e-9) dir = QPointF(1, 0), len = 1;
    dir /= len;
    const double over = hullHalfW * pxPerM;
    const QPointF a2 = a - dir * over, b2 = b + dir * over;
    const QPointF nrm(dir.y(), -dir.x());  // points up on screen
    QPolygonF bar;
    bar << a2 << b2 << b2 + nrm * hullH * pxPerM << a2 + nrm * hullH * pxPerM;
    p.setPen(QPen(legCol.isValid() ? legCol : axisColour(), 1.2));
    p.setBrush(legCol.isValid() ? QColor(0, 0, 0, 0) : QColor(190, 200, 215));
    p.drawPolygon(bar);
    p.setBrush(Qt::NoBrush);
    if (!rig.hull.rigid) {
      p.setPen(QPen(legCol.isValid() ? legCol : axisColour(), width * 0.6, Qt::DashLine));
      QPolygonF line;
      for (int i : top) line << nodePt(i, deformed);
      p.drawPolyline(line);
    }
    (void)hn;
  };

  if (shape_) drawFrameLines(false, QColor(185, 185, 185), 2.0);
  drawFrameLines(shape_.has_value(), QColor(), 4.0);

  const double sym = std::clamp(0.025 * height * pxPerM, 5.0, 12.0);
  // Supports (triangles) and their springs; joints (circles: a spring, dots: rigid).
  for (std::size_t l = 0; l < rig.legs.size(); ++l) {
    const LegSpec& leg = rig.legs[l];
    const QPointF base = P(leg.x, 0.0);
    QPolygonF tri;
    tri << base << base + QPointF(-sym, groundY - base.y()) << base + QPointF(sym, groundY - base.y());
    p.setPen(QPen(axisColour(), 1.2));
    p.setBrush(QColor(235, 235, 235));
    p.drawPolygon(tri);
    p.setBrush(Qt::NoBrush);
    if (leg.support.kr && *leg.support.kr > 0) {
      p.setPen(QPen(seriesColour(1), 1.6));
      drawSpiral(p, base + QPointF(-sym * 1.6, -sym * 0.2), sym * 0.9);
    }
    if (labels_) {
      auto k = [](const std::optional<double>& v, const char* name, const char* unit) {
        return QString("%1 %2").arg(name, v ? num(*v) + " " + unit : QString("rigid"));
      };
      QStringList s;
      s << QString("support %1 (leg %2, x%3):").arg(QString::fromStdString(leg.support.name.empty() ? leg.id : leg.support.name),
                                               QString::fromStdString(leg.id))
                .arg(leg.multiplicity)
        << k(leg.support.kr, "kr", "N m/rad");
      if (leg.support.kx) s << k(leg.support.kx, "kx", "N/m");
      if (leg.support.ky) s << k(leg.support.ky, "ky", "N/m");
      p.setPen(axisColour());
      p.drawText(QRectF(plot.left() + 6, groundY + 8 + l * lf.height(), plot.width() - 12, lf.height()),
                 Qt::AlignLeft | Qt::AlignVCenter, s.join("  "));
    }
    for (int end = 0; end < 2; ++end) {
      const auto& kr = end == 0 ? leg.joints.supportKr : leg.joints.hullKr;
      const QPointF c = P(leg.x, end == 0 ? 0.0 : leg.length);
      if (shape_) continue;
      if (kr) {
        p.setPen(QPen(seriesColour(2), 1.8));
        p.setBrush(Qt::white);
        p.drawEllipse(c, sym * 0.55, sym * 0.55);
        if (labels_) p.drawText(QRectF(c.x() + sym, c.y() - lf.height() - 2, 200, lf.height()), Qt::AlignLeft,
                                QString("joint kr %1 N m/rad").arg(num(*kr)));
      } else {
        p.setPen(Qt::NoPen);
        p.setBrush(axisColour());
        p.drawEllipse(c, 2.5, 2.5);
      }
      p.setBrush(Qt::NoBrush);
    }
  }
  // Mesh nodes.
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(60, 60, 60));
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    if (nodes[i].leg >= 0) p.drawEllipse(nodePt(i, shape_.has_value()), 1.6, 1.6);
  // Lumped masses.
  for (const LumpedMass& m : rig.lumpedMasses) {
    int n;
    try {
      n = model_.nodeAt(m.at);
    } catch (...) {
      continue;
    }
    const QPointF c = nodePt(n, shape_.has_value());
    p.setPen(QPen(axisColour(), 1.0));
    p.setBrush(seriesColour(4));
    p.drawRect(QRectF(c.x() - sym * 0.6, c.y() - sym * 0.6, sym * 1.2, sym * 1.2));
    if (labels_ && !shape_) {
      p.setPen(axisColour());
      p.drawText(QRectF(c.x() - 230 - sym, c.y() - lf.height() / 2, 230, lf.height()), Qt::AlignRight | Qt::AlignVCenter,
                 QString("%1 %2 kg").arg(QString::fromStdString(m.label)).arg(num(m.mass)));
    }
  }
  // Interface.
  if (interface_ && interface_->leg >= 0 && interface_->leg < static_cast<int>(rig.legs.size())) {
    const LegSpec& leg = rig.legs[interface_->leg];
    const QPointF c = P(leg.x, interface_->interfaceHeight);
    p.setPen(QPen(warningColour(), 2.0, Qt::DashLine));
    p.drawLine(c + QPointF(-3 * sym, 0), c + QPointF(3 * sym, 0));
    if (labels_ && !shape_) {
      p.setPen(warningColour());
      p.drawText(QRectF(c.x() - 3 * sym - 230, c.y() + 2, 226, lf.height()), Qt::AlignRight | Qt::AlignTop,
                 QString("interface %1 m").arg(num(interface_->interfaceHeight)));
    }
  }
  // Sensors: a triangle pointing at the leg, labels stacked on the right.
  std::vector<double> usedY;
  for (const ChannelSpec& ch : sensors_) {
    int n;
    try {
      n = model_.nodeAt(ch.at);
    } catch (...) {
      continue;
    }
    QPointF c = nodePt(n, shape_.has_value());
    if (ch.at.isHull()) c += QPointF(0, -hullH * pxPerM * 0.5);
    const bool force = ch.quantity == "force";
    const QColor col = force ? seriesColour(1) : seriesColour(5).darker(130);
    QPolygonF tri;
    tri << c + QPointF(4, 0) << c + QPointF(4 + sym * 1.4, -sym * 0.7) << c + QPointF(4 + sym * 1.4, sym * 0.7);
    p.setPen(QPen(col.darker(140), 1.0));
    p.setBrush(col);
    p.drawPolygon(tri);
    if (labels_ && !shape_) {
      double y = c.y();
      for (double u : usedY)
        if (std::abs(u - y) < lf.height()) y = u + lf.height();
      usedY.push_back(y);
      p.setPen(axisColour());
      p.drawText(QRectF(c.x() + 8 + sym * 1.6, y - lf.height() / 2, 260, lf.height()), Qt::AlignLeft | Qt::AlignVCenter,
                 QString("%1 %2").arg(QString::fromStdString(ch.channel), quantityShort(ch.quantity)));
    }
  }
  p.restore();
}

FigurePtr makeRigFigure(const Session& s) {
  std::optional<SubstructureSpec> iface;
  if (s.identification) iface = s.identification->substructure;
  const QString name = QString::fromStdString(s.rig.name.empty() ? s.name : s.rig.name);
  return std::make_shared<RigFigure>(buildSessionModel(s), s.channels, iface, name);
}

FigurePtr makeModesFigure(const Session& s, int count) {
  const FrameModel model = buildSessionModel(s);
  const ModalResult r = modalAnalysis(model);
  auto grid = std::make_shared<FigureGrid>();
  grid->title = QString("Mode shapes: %1").arg(QString::fromStdString(s.rig.name.empty() ? s.name : s.rig.name));
  const int n = std::min<int>(count, static_cast<int>(r.omega.size()));
  grid->columns = std::min(n, 4);
  grid->cellSize = QSize(380, 560);
  std::optional<SubstructureSpec> iface;
  if (s.identification) iface = s.identification->substructure;
  const Eigen::VectorXd f = r.frequencyHz();
  for (int k = 0; k < n; ++k) {
    auto fig = std::make_shared<RigFigure>(model, std::vector<ChannelSpec>{}, iface);
    fig->setShowLabels(false);
    fig->setModeShape(r.phi.col(k), QString("mode %1: %2 Hz").arg(k + 1).arg(num(f[k], 4)));
    grid->cells.push_back(fig);
  }
  return grid;
}

}  // namespace spud::plot
