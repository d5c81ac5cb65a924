// spudlab-cli plot KIND SESSION --out FILE.png|.pdf: renders a plot of the application
// offscreen, through the same spudlab_plot figures the GUI's widgets paint.
//   rig         drawing of the 2-D frame (legs, hull, supports, joints, sensors, interface)
//   modes       mode shapes of the first modes (--count N, default 4)
//   frf         hull and sensor acceleration FRFs of the complete model (--fmin/--fmax Hz)
//   excitation  time plot + Welch PSD of a drive WAV (--wav FILE, else the session's first
//               dynamic test's excitation)
//   scope       time plots of all channels of a scope CSV (--record FILE, else the
//               session's first dynamic test's record), clipping highlighted
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "acquisition/scope/scope_import.h"
#include "app/cli/command_registry.h"
#include "app/cli/commands/session_source.h"
#include "app/plot/excitation_figure.h"
#include "app/plot/frf_figure.h"
#include "app/plot/render.h"
#include "app/plot/rig_figure.h"
#include "app/plot/scope_figure.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

namespace fs = std::filesystem;

fs::path sessionFile(const Session& s, const std::optional<std::string>& given, bool excitation) {
  if (given) return *given;
  for (std::size_t i = 0; i < s.dynamicTests.size(); ++i) {
    const DynamicTestSpec& d = s.dynamicTests[i];
    const std::string& rel = excitation ? d.excitation : d.record;
    if (!rel.empty())
      return s.resolve(rel, "dynamic_tests[" + std::to_string(i) + "]." + (excitation ? "excitation" : "record"));
  }
  throw UsageError{std::string("this session has no dynamic test with ") + (excitation ? "an excitation WAV: give --wav FILE" : "a scope record: give --record FILE")};
}

int runPlot(const CliArgs& args, std::ostream& out, std::ostream& err) {
  (void)err;
  if (args.positionals().size() < 2) throw UsageError{"give a plot KIND and a SESSION (folder, session.json or built-in rig)"};
  const std::string kind = args.positionals()[0];
  const auto outPath = args.option("out");
  if (!outPath) throw UsageError{"--out FILE.png|FILE.pdf is required"};
  // loadSessionOrRig reads the first positional: hand it the session alone.
  std::vector<std::string> rest(args.positionals().begin() + 1, args.positionals().end());
  if (const auto rig = args.option("rig")) rest.insert(rest.end(), {"--rig", *rig});
  const Session s = loadSessionOrRig(CliArgs(rest, {}, {"rig"}));

  plot::ensureOffscreenGuiApplication();
  plot::FigurePtr fig;
  if (kind == "rig") {
    fig = plot::makeRigFigure(s);
  } else if (kind == "modes") {
    const long count = args.integer("count", 4);
    if (count < 1 || count > 12) throw UsageError{"--count must be 1..12"};
    fig = plot::makeModesFigure(s, static_cast<int>(count));
  } else if (kind == "frf") {
    plot::FrfOptions o;
    if (args.option("fmin")) o.lowHz = args.number("fmin", 0);
    if (args.option("fmax")) o.highHz = args.number("fmax", 0);
    o.points = static_cast<int>(args.integer("points", 2000));
    if (o.points < 2 || o.points > 1000000) throw UsageError{"--points must be 2..1000000"};
    fig = plot::makeFrfFigure(s, o);
  } else if (kind == "excitation") {
    fig = plot::makeExcitationFigure(sessionFile(s, args.option("wav"), true));
  } else if (kind == "scope") {
    const fs::path rec = sessionFile(s, args.option("record"), false);
    plot::ScopeFigureOptions o;
    o.channelMap = s.channels;
    if (args.option("rail-low")) o.railLow = args.number("rail-low", 0);
    if (args.option("rail-high")) o.railHigh = args.number("rail-high", 0);
    acq::ImportOptions io;
    io.railLow = o.railLow;
    io.railHigh = o.railHigh;
    fig = plot::makeScopeFigure(acq::importScopeCsv(rec, io), o);
  } else {
    throw UsageError{"unknown plot kind '" + kind + "' (rig, modes, frf, excitation, scope)"};
  }
  QSize size = fig->preferredSize();
  if (args.option("width")) size.setWidth(static_cast<int>(args.integer("width", size.width())));
  if (args.option("height")) size.setHeight(static_cast<int>(args.integer("height", size.height())));
  if (size.width() < 100 || size.height() < 100 || size.width() > 20000 || size.height() > 20000)
    throw UsageError{"--width and --height must be 100..20000 px"};
  plot::saveFigure(*fig, *outPath, size);
  if (args.flag("json")) {
    out << nlohmann::json{{"kind", kind}, {"file", *outPath}, {"width_px", size.width()}, {"height_px", size.height()}}.dump(2)
        << "\n";
  } else {
    out << "wrote " << *outPath << " (" << kind << ", " << size.width() << " x " << size.height() << " px)\n";
  }
  return 0;
}

const bool registered = registerCommand(
    {"plot", "render a plot of the application to PNG or PDF (offscreen)",
     "plot rig|modes|frf|excitation|scope SESSION_OR_RIG --out FILE.png|FILE.pdf [--width PX] [--height PX]\n"
     "       [--count N] (modes) [--fmin HZ] [--fmax HZ] [--points N] (frf) [--wav FILE] (excitation)\n"
     "       [--record FILE] [--rail-low V] [--rail-high V] (scope) [--json]",
     {"json"},
     {"out", "rig", "count", "fmin", "fmax", "points", "wav", "record", "rail-low", "rail-high", "width", "height"},
     &runPlot});

}  // namespace
}  // namespace spud::cli
