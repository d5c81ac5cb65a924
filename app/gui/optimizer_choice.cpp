#include "app/gui/optimizer_choice.h"

namespace spud::gui {

QComboBox* makeOptimizerChoice(const QString& objectName) {
  auto* c = new QComboBox;
  c->setObjectName(objectName);
  c->addItem(QComboBox::tr("SSRM over iGAMAS (the thesis)"), "ssrm");
  c->addItem(QComboBox::tr("CMA-ES (pagmo)"), "cmaes");
  c->addItem(QComboBox::tr("Differential evolution (pagmo)"), "de");
  c->setToolTip(QComboBox::tr("The global search. The library optimisers get the same budget (runs x generations of 30) and "
                              "may stop earlier once converged; they evaluate one individual at a time"));
  return c;
}

}  // namespace spud::gui
