// spudlab-cli modes: natural frequencies and mode shapes of the complete structure and,
// with --substructure, of the identification substructure with its interface fixed.
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "app/cli/commands/session_source.h"
#include "core/session/session_model.h"
#include "core/analysis/modal.h"
#include "core/analysis/substructure.h"
#include "core/model/frame_model.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

using nlohmann::json;

// Mode shape as the horizontal, vertical and rotational displacement of every node.
json modeShape(const FrameModel& m, const Eigen::VectorXd& phi) {
  json nodes = json::array();
  for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i) {
    const FrameNode& n = m.nodes()[i];
    nodes.push_back({{"leg", n.leg}, {"x_m", n.x}, {"y_m", n.y},
                     {"u", m.selector(i, Component::U).dot(phi)},
                     {"v", m.selector(i, Component::V).dot(phi)},
                     {"theta", m.selector(i, Component::Theta).dot(phi)}});
  }
  return nodes;
}

json modesJson(const ModalResult& r, long count, const std::function<json(const Eigen::VectorXd&)>& shape) {
  json out = json::array();
  for (Eigen::Index k = 0; k < std::min<Eigen::Index>(count, r.omega.size()); ++k) {
    json m{{"mode", k + 1}, {"frequency_hz", r.frequencyHz()[k]}, {"omega_rad_s", r.omega[k]}};
    if (shape) m["shape"] = shape(r.phi.col(k));
    out.push_back(m);
  }
  return out;
}

int runModes(const CliArgs& args, std::ostream& out, std::ostream& err) {
  const Session s = loadSessionOrRig(args);
  const long count = args.integer("count", 10);
  if (count < 1) throw UsageError{"--count must be at least 1"};
  const bool shapes = !args.flag("no-shapes");
  const FrameModel model = buildSessionModel(s);
  const ModalResult complete = modalAnalysis(model);
  json doc{{"rig", s.rig.name.empty() ? s.name : s.rig.name}, {"dofs", model.dofCount()}};
  doc["complete"] = modesJson(complete, count, shapes ? std::function<json(const Eigen::VectorXd&)>(
                                                            [&](const Eigen::VectorXd& p) { return modeShape(model, p); })
                                                      : nullptr);
  if (args.flag("substructure")) {
    if (!s.identification)
      throw InputError("identification.substructure", "this session defines no substructure (use a session with an identification block)");
    const SubstructureSpec& ss = s.identification->substructure;
    const Substructure sub = Substructure::onLeg(model, structuralMatrices(model), ss.leg, 0.0, ss.interfaceHeight);
    const ModalResult r = modalAnalysis(sub.Krr, sub.Mrr, [&](int i) { return model.dofLabel(sub.internalDofs()[i]); });
    doc["substructure"] = modesJson(r, count, shapes ? std::function<json(const Eigen::VectorXd&)>([&](const Eigen::VectorXd& p) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(model.dofCount());
      for (Eigen::Index i = 0; i < sub.nr(); ++i) g[sub.internalDofs()[i]] = p[i];
      return modeShape(model, g);
    }) : nullptr);
    doc["substructure_definition"] = {{"leg", ss.leg}, {"interface_height_m", ss.interfaceHeight},
                                      {"internal_dofs", sub.nr()}, {"interface_dofs", sub.nj()}};
  }
  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << "Natural frequencies of " << doc["rig"].get<std::string>() << " (" << model.dofCount() << " DOFs)\n";
  for (const json& m : doc["complete"]) out << "  mode " << m["mode"] << ": " << m["frequency_hz"].get<double>() << " Hz\n";
  if (doc.contains("substructure")) {
    out << "Substructure (interface fixed):\n";
    for (const json& m : doc["substructure"]) out << "  mode " << m["mode"] << ": " << m["frequency_hz"].get<double>() << " Hz\n";
  }
  (void)err;
  return 0;
}

const bool registered = registerCommand({"modes", "natural frequencies and mode shapes of a rig",
                                         "modes SESSION_OR_RIG [--rig NAME] [--substructure] [--count N] [--no-shapes] [--json]",
                                         {"json", "substructure", "no-shapes"}, {"rig", "count"}, &runModes});

}  // namespace
}  // namespace spud::cli
