// spudlab-cli campaign SESSION --report OUT_DIR [--json]: the whole chain on a session
// (issue 9): static fits, impact frequencies, model calibration (dry run), identification
// in both domains, diagnosis; then the report (report.html with its figures, campaign.json).
// Each step is the same registered command a technician would type, run in-process, so the
// campaign and the single commands cannot drift apart; the report lists each step's
// command line. A step that does not apply (no impact tests...) is skipped with the reason;
// a failing step is reported and the others still run; the exit code is non-zero if any
// step failed. The session itself is never written.
#include <chrono>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "app/plot/render.h"
#include "app/plot/rig_figure.h"
#include "app/plot/frf_figure.h"
#include "app/plot/scope_figure.h"
#include "app/plot/excitation_figure.h"
#include "app/report/campaign_document.h"
#include "app/report/campaign_figures.h"
#include "app/report/campaign_report.h"
#include "app/report/report_pdf.h"
#include "acquisition/scope/scope_import.h"
#include "core/session/session.h"
#include "core/util/atomic_file.h"
#include "core/util/content_hash.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

std::string quoteArg(const std::string& a) {
  if (!a.empty() && a.find_first_of(" \t\"'\\$") == std::string::npos) return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string commandLine(const std::vector<std::string>& argv) {
  std::string s = "spudlab-cli";
  for (const auto& a : argv) {
    s += ' ';
    s += quoteArg(a);
  }
  return s;
}

// Runs one registered command with --json and returns its step record.
ordered_json runStep(const std::string& name, std::vector<std::string> argv, std::ostream& err) {
  argv.push_back("--json");
  ordered_json step{{"name", name}, {"command", commandLine(argv)}};
  const auto t0 = Clock::now();
  err << "campaign: " << name << " ...\n";
  try {
    const Command& cmd = commands().at(argv.front());
    const std::vector<std::string> rest(argv.begin() + 1, argv.end());
    std::ostringstream out;
    const int rc = cmd.run(CliArgs(rest, cmd.flags, cmd.options), out, err);
    ordered_json result = ordered_json::parse(out.str());
    if (rc != 0) {
      step["status"] = "failed";
      step["message"] = result.value("message", "the command exited with code " + std::to_string(rc));
    } else {
      step["status"] = "ok";
    }
    step["result"] = std::move(result);
  } catch (const UsageError& e) {
    step["status"] = "failed", step["message"] = e.message;
  } catch (const std::exception& e) {
    step["status"] = "failed", step["message"] = e.what();
  }
  step["elapsed_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  if (step["status"] == "failed") err << "campaign: " << name << " failed: " << step["message"].get<std::string>() << "\n";
  return step;
}

ordered_json skipped(const std::string& name, const std::string& why) {
  return {{"name", name}, {"status", "skipped"}, {"message", why}, {"elapsed_s", 0.0}};
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The report folder: created, or empty, or one that holds only what a campaign writes
// (an earlier report, or one a killed campaign left half made, with its checkpoints);
// anything else is refused so that a typo cannot scatter files into a data folder.
void prepareReportFolder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "--report must be a folder, and this is a file");
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      const bool ours = n == "campaign.json" || n == "report.html" || n == "report.pdf" || n == "figures" ||
                        n == "checkpoints" || n.rfind(".campaign.json.tmp-", 0) == 0 || n.rfind(".report.html.tmp-", 0) == 0 ||
                        n.rfind(".report.pdf.tmp-", 0) == 0;
      if (!ours)
        throw InputError(dir.string(), "the report folder is not empty and holds more than a campaign report ('" + n +
                                           "'); give a new or empty folder");
    }
  }
  fs::create_directories(dir / "figures", ec);
  if (!ec) fs::create_directories(dir / "checkpoints", ec);
  if (ec) throw InputError(dir.string(), "cannot create the report folder: " + ec.message());
}

std::string sentence(const ordered_json& doc) {
  if (const ordered_json* d = report::stepResult(doc, "diagnosis")) return (*d)["verdict"].value("sentence", "");
  for (const auto& st : doc["steps"])
    if (st.value("status", "") == "failed")
      return "The " + st["name"].get<std::string>() + " step failed: " + st["message"].get<std::string>();
  return "No diagnosis ran.";
}

int runCampaign(const CliArgs& args, std::ostream& out, std::ostream& err) {
  const auto t0 = Clock::now();
  if (args.positionals().size() != 1) throw UsageError{"give one session folder"};
  const auto reportOpt = args.option("report");
  if (!reportOpt) throw UsageError{"--report OUT_DIR is required"};
  const std::string folder = args.positionals()[0];
  const Session s = readSession(folder);
  const fs::path reportDir = *reportOpt;
  prepareReportFolder(reportDir);
  const std::string seed = std::to_string(args.integer("seed", 1));
  const std::string jobs = std::to_string(args.integer("jobs", 1));

  ordered_json steps = ordered_json::array();
  const StaticTestsSpec& st = s.staticTests;
  if (st.springsFile)
    steps.push_back(runStep("springs", {"calibrate", "springs", s.resolve(*st.springsFile, "static_tests.springs.file").string(),
                                        "--half-length", std::to_string(st.halfPlateLength)}, err));
  else
    steps.push_back(skipped("springs", "the session has no static_tests.springs"));
  if (st.legsFile)
    steps.push_back(runStep("legs", {"calibrate", "legs", s.resolve(*st.legsFile, "static_tests.legs.file").string(), "--gravity",
                                     std::to_string(st.gravity)}, err));
  else
    steps.push_back(skipped("legs", "the session has no static_tests.legs"));
  if (!s.impactTests.empty())
    steps.push_back(runStep("impact", {"impact", "--session", folder}, err));
  else
    steps.push_back(skipped("impact", "the session has no impact_tests"));
  if (st.legsFile || !s.impactTests.empty())
    steps.push_back(runStep("model_calibration", {"calibrate", "model", folder, "--dry-run"}, err));
  else
    steps.push_back(skipped("model_calibration", "no static sway table and no impact test to calibrate against"));

  std::vector<std::string> pass;  // handed on to identify and diagnose
  if (const auto v = args.option("records")) pass = {"--records", *v};
  const bool dynamic = s.identification && !s.dynamicTests.empty();
  for (const char* domain : {"time", "frequency"}) {
    const std::string name = std::string("identification_") + domain;
    if (!dynamic) {
      steps.push_back(skipped(name, "the session has no identification block or no shaker records"));
      continue;
    }
    // Finished records are checkpointed in the report folder: a campaign killed during the
    // identification resumes there when run again with the same settings. Once the step
    // is done its result lives in campaign.json and the checkpoint goes.
    const fs::path checkpoint = reportDir / "checkpoints" / (name + ".json");
    std::vector<std::string> a{"identify", folder, "--domain", domain, "--seed", seed, "--jobs", jobs, "--checkpoint", checkpoint.string()};
    a.insert(a.end(), pass.begin(), pass.end());
    for (const char* o : {"generations", "runs", "optimizer"})
      if (const auto v = args.option(o)) a.insert(a.end(), {std::string("--") + o, *v});
    steps.push_back(runStep(name, a, err));
    std::error_code ec;
    if (steps.back()["status"] == "ok") fs::remove(checkpoint, ec);
  }
  {
    std::vector<std::string> a{"diagnose", folder, "--seed", seed, "--jobs", jobs};
    a.insert(a.end(), pass.begin(), pass.end());
    for (const char* o : {"effects", "folds"})
      if (const auto v = args.option(o)) a.insert(a.end(), {std::string("--") + o, *v});
    steps.push_back(runStep("diagnosis", a, err));
  }

  bool ok = true;
  for (const auto& stp : steps) ok &= stp["status"] != "failed";
  int revision = 0;
  if (s.raw.contains("revision") && s.raw["revision"].is_object()) revision = s.raw["revision"].value("number", 0);
  ordered_json doc{{"session", {{"folder", fs::absolute(s.folder).string()},
                                {"name", s.name},
                                {"revision", revision},
                                {"content_hash", contentHashHex(readFile(s.folder / "session.json"))}}},
                   {"software_version", SPUDLAB_VERSION},
                   {"started_utc", utcNow()},
                   {"options", {{"seed", std::stoll(seed)}, {"jobs", std::stoll(jobs)}, {"optimizer", args.option("optimizer", "ssrm")}}},
                   {"steps", steps},
                   {"ok", ok}};
  doc["summary"] = {{"sentence", sentence(doc)}};

  // Figures: the application's own plots (same code as the GUI) plus the campaign's.
  err << "campaign: figures ...\n";
  plot::ensureOffscreenGuiApplication();
  std::vector<report::ReportFigure> figures;
  auto add = [&](const std::string& file, const std::string& caption, const std::function<plot::FigurePtr()>& make) {
    try {
      const plot::FigurePtr f = make();
      if (!f) return;
      plot::savePng(*f, reportDir / "figures" / file);
      figures.push_back({"figures/" + file, caption});
    } catch (const std::exception& e) {
      err << "campaign: figure " << file << " not drawn: " << e.what() << "\n";
      doc["figure_errors"].push_back(file + ": " + e.what());
    }
  };
  add("rig.png", "The rig as the session describes it (legs, hull, supports, sensors, interface)",
      [&] { return plot::makeRigFigure(s); });
  add("modes.png", "Mode shapes of the session's model", [&] { return plot::makeModesFigure(s, 4); });
  add("frf.png", "Acceleration FRFs of the complete model", [&]() -> plot::FigurePtr { return plot::makeFrfFigure(s); });
  if (!s.dynamicTests.empty() && !s.dynamicTests.front().excitation.empty())
    add("excitation.png", "Drive signal of " + s.dynamicTests.front().label + " (time and PSD)", [&]() -> plot::FigurePtr {
      return plot::makeExcitationFigure(s.resolve(s.dynamicTests.front().excitation, "dynamic_tests[0].excitation"));
    });
  if (!s.dynamicTests.empty())
    add("scope.png", "Shaker record " + s.dynamicTests.front().label + " as imported (clipping highlighted)", [&]() -> plot::FigurePtr {
      plot::ScopeFigureOptions o;
      o.channelMap = s.channels;
      return plot::makeScopeFigure(acq::importScopeCsv(s.resolve(s.dynamicTests.front().record, "dynamic_tests[0].record")), o);
    });
  add("fixity.png", "Identified support fixity per record and domain against the spring test",
      [&] { return report::makeFixityFigure(doc); });
  add("gap_map.png", "Gap map: residual gap over its noise floor per channel and band (1 = at the floor)",
      [&] { return report::makeGapMapFigure(doc); });
  doc["figures"] = ordered_json::array();
  for (const auto& f : figures) doc["figures"].push_back({{"file", f.file}, {"caption", f.caption}});
  doc["elapsed_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  writeFileAtomically(reportDir / "campaign.json", doc.dump(2) + "\n");
  const std::string html = report::campaignHtml(doc, figures);
  writeFileAtomically(reportDir / "report.html", html);
  report::writeReportPdf(html, reportDir, "report.pdf", "SpudLab campaign report: " + s.name);

  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
  } else {
    out << "Campaign on " << s.folder.string() << ":\n";
    for (const auto& stp : steps)
      out << "  " << stp["name"].get<std::string>() << ": " << stp["status"].get<std::string>()
          << (stp.contains("message") ? " (" + stp["message"].get<std::string>() + ")" : "") << "\n";
    out << doc["summary"]["sentence"].get<std::string>() << "\n";
    out << "Report: " << (reportDir / "report.html").string() << " (and report.pdf)\n";
  }
  return ok ? 0 : 1;
}

const bool registered = registerCommand(
    {"campaign", "the whole chain on a session (static, impact, calibration, identification, diagnosis) and its report",
     "campaign SESSION --report OUT_DIR [--seed S] [--jobs J] [--records F1,F2,...] [--generations N] [--runs N] [--optimizer ssrm|cmaes|de]\n"
     "       [--effects all|name,...] [--folds K] [--json]",
     {"json"}, {"report", "seed", "jobs", "records", "generations", "runs", "optimizer", "effects", "folds"}, &runCampaign});

}  // namespace
}  // namespace spud::cli
