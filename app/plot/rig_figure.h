#pragma once
// The drawing of a rig's 2-D frame at true scale (equal axes, metres): legs, hull,
// supports with their springs, leg joints, lumped masses, sensor positions (from the
// session's channels) and the identification interface; or, with a mode shape, the
// undeformed frame in grey under the deformed one.
#include <Eigen/Core>
#include <QString>
#include <optional>
#include <vector>

#include "app/plot/figure.h"
#include "core/model/frame_model.h"
#include "core/session/session.h"

namespace spud::plot {

class RigFigure : public Figure {
 public:
  // `model` gives the geometry (copied); sensors and interface are optional decorations.
  RigFigure(FrameModel model, std::vector<ChannelSpec> sensors = {}, std::optional<SubstructureSpec> interface = {},
            QString title = {});

  // Draws the deformed shape `phi` (model DOFs), scaled so that the largest nodal
  // displacement is 12 % of the frame's height; `label` becomes the title.
  void setModeShape(const Eigen::VectorXd& phi, const QString& label);
  void setShowLabels(bool on) { labels_ = on; }

  void draw(QPainter& p, const QRectF& area) const override;
  QSize preferredSize() const override { return {620, 760}; }

 private:
  FrameModel model_;
  std::vector<ChannelSpec> sensors_;
  std::optional<SubstructureSpec> interface_;
  QString title_;
  std::optional<Eigen::VectorXd> shape_;
  bool labels_ = true;
};

// The rig drawing of a session (sensors = its channels, interface = its identification
// substructure). Throws InputError for a rig the model cannot be built from.
FigurePtr makeRigFigure(const Session& s);

// The first `count` mode shapes of the complete structure in a grid, titled with their
// frequencies. Throws NumericalError for a mechanism or a buckled rig.
FigurePtr makeModesFigure(const Session& s, int count = 4);

}  // namespace spud::plot
