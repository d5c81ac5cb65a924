#pragma once
// The optimizer chooser of the Identification and Campaign pages: SSRM (the thesis's, the
// default) or pagmo's CMA-ES or DE. Each item's data is the name `spudlab-cli identify
// --optimizer` takes (ident::optimizerFromName).
#include <QComboBox>

namespace spud::gui {

QComboBox* makeOptimizerChoice(const QString& objectName);

}  // namespace spud::gui
