#include "app/report/campaign_report.h"

#include "app/report/campaign_document.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

namespace spud::report {

using nlohmann::ordered_json;

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

std::string fmt(double v, const char* f = "%.5g") {
  if (!std::isfinite(v)) return "&ndash;";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A number from j[key] (null, missing or not a number: a dash).
std::string num(const ordered_json& j, const std::string& key, const char* f = "%.5g") {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return "&ndash;";
  return fmt(j[key].get<double>(), f);
}

std::string text(const ordered_json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) return "";
  return j[key].is_string() ? escapeHtml(j[key].get<std::string>()) : escapeHtml(j[key].dump());
}

class Table {
 public:
  explicit Table(std::ostringstream& o, std::initializer_list<const char*> head) : o_(o) {
    o_ << "<table><tr>";
    for (const char* h : head) o_ << "<th>" << h << "</th>";
    o_ << "</tr>\n";
  }
  ~Table() { o_ << "</table>\n"; }
  void row(std::initializer_list<std::string> cells) {
    o_ << "<tr>";
    for (const auto& c : cells) o_ << "<td>" << c << "</td>";
    o_ << "</tr>\n";
  }

 private:
  std::ostringstream& o_;
};

void stepNote(std::ostringstream& o, const ordered_json& c, const std::string& name) {
  const ordered_json* s = findStep(c, name);
  if (!s) return;
  const std::string st = s->value("status", "");
  if (st == "skipped") o << "<p class=note>Not run: " << text(*s, "message") << "</p>\n";
  if (st == "failed") o << "<p class=fail>Failed: " << text(*s, "message") << "</p>\n";
  if (s->contains("command")) o << "<p class=cmd><code>" << text(*s, "command") << "</code></p>\n";
}

void warnings(std::ostringstream& o, const ordered_json& r) {
  if (!r.contains("warnings") || !r["warnings"].is_array() || r["warnings"].empty()) return;
  o << "<ul class=warn>";
  for (const auto& w : r["warnings"]) o << "<li>" << escapeHtml(w.is_string() ? w.get<std::string>() : w.dump()) << "</li>";
  o << "</ul>\n";
}

void staticSection(std::ostringstream& o, const ordered_json& c) {
  o << "<h2>Static tests</h2>\n<h3>Spring supports (thesis 5.2.1)</h3>\n";
  stepNote(o, c, "springs");
  if (const ordered_json* r = stepResult(c, "springs")) {
    Table t(o, {"support", "K (N m/rad)", "standard error", "95% half-width", "lack of fit"});
    for (const auto& s : (*r)["supports"])
      t.row({text(s, "name"), num(s, "K_Nm_per_rad", "%.1f"), num(s, "std_error", "%.3g"), num(s, "ci95_half_width", "%.3g"),
             s.contains("lack_of_fit") ? text(s["lack_of_fit"], "verdict") : ""});
  }
  if (const ordered_json* r = stepResult(c, "springs")) warnings(o, *r);
  o << "<h3>Leg sway stiffness, supports blocked (thesis 5.2.2)</h3>\n";
  stepNote(o, c, "legs");
  if (const ordered_json* r = stepResult(c, "legs")) {
    Table t(o, {"estimate", "stiffness (N/m)", "standard error", "description"});
    for (const auto& e : (*r)["estimates"])
      t.row({text(e, "method"), num(e, "stiffness_N_per_m", "%.0f"), num(e, "std_error", "%.3g"), text(e, "description")});
    warnings(o, *r);
  }
}

void impactSection(std::ostringstream& o, const ordered_json& c) {
  o << "<h2>Impact tests</h2>\n";
  stepNote(o, c, "impact");
  if (const ordered_json* r = stepResult(c, "impact")) {
    o << "<p>" << num(*r, "hits", "%.0f") << " hits at " << num(*r, "sample_rate_hz", "%.0f") << " S/s, resolution "
      << num(*r, "resolution_hz", "%.3g") << " Hz.</p>\n";
    Table t(o, {"mode", "frequency (Hz)", "uncertainty (Hz)", "damping ratio", "half-power damping"});
    int m = 1;
    for (const auto& e : (*r)["modes"])
      t.row({std::to_string(m++), num(e, "frequency_hz", "%.4f"), num(e, "uncertainty_hz", "%.2g"), num(e, "damping_ratio", "%.4f"),
             num(e, "half_power_damping_ratio", "%.4f")});
    warnings(o, *r);
  }
}

void calibrationSection(std::ostringstream& o, const ordered_json& c) {
  o << "<h2>Model calibration</h2>\n";
  stepNote(o, c, "model_calibration");
  const ordered_json* r = stepResult(c, "model_calibration");
  if (!r) return;
  if (r->value("refused", false)) {
    o << "<p class=fail>Refused: " << text(*r, "message") << "</p>\n";
    return;
  }
  o << "<p>A dry run: the campaign does not change the session. <code>spudlab-cli calibrate model SESSION</code> writes "
       "the calibrated rig as a new revision.</p>\n";
  {
    Table t(o, {"parameter", "start", "value", "standard error", "unit"});
    for (const auto& p : (*r)["parameters"])
      t.row({text(p, "name"), num(p, "initial"), num(p, "value"), num(p, "std_error", "%.3g"), text(p, "unit")});
  }
  Table t(o, {"measurement", "measured", "uncertainty", "model before", "model after", "unit"});
  for (const auto& m : (*r)["residuals"])
    t.row({text(m, "quantity"), num(m, "measured"), num(m, "uncertainty", "%.3g"), num(m, "model_before"), num(m, "model_after"),
           text(m, "unit")});
}

void identificationSection(std::ostringstream& o, const ordered_json& c) {
  o << "<h2>Identification of the support fixity</h2>\n";
  for (const auto& [name, title] : {std::pair<const char*, const char*>{"identification_time", "Time domain (eq. 3.5)"},
                                    {"identification_frequency", "Frequency domain (eq. 4.1)"}}) {
    o << "<h3>" << title << "</h3>\n";
    stepNote(o, c, name);
    const ordered_json* r = stepResult(c, name);
    if (!r) continue;
    {
      Table t(o, {"record", "support k<sub>r</sub> (N m/rad)", "SE", "&alpha; (1/s)", "&beta; (s)", "fitness", "at a bound"});
      for (const auto& rec : (*r)["records"]) {
        std::string bounds;
        for (const auto& b : rec["at_bound"]) bounds += (bounds.empty() ? "" : ", ") + escapeHtml(b.is_string() ? b.get<std::string>() : b.dump());
        t.row({text(rec, "label"), num(rec["parameters"], "support_kr", "%.1f"), num(rec["std_errors"], "support_kr", "%.2g"),
               num(rec["parameters"], "alpha", "%.4g"), num(rec["parameters"], "beta", "%.4g"), num(rec, "fitness", "%.4g"),
               bounds.empty() ? "" : "<span class=fail>" + bounds + "</span>"});
      }
    }
    const ordered_json& s = (*r)["summary"]["support_kr"];
    o << "<p>Mean " << num(s, "mean", "%.1f") << " N m/rad (std " << num(s, "std", "%.3g") << "), static reference "
      << num(s, "reference", "%.1f") << " N m/rad: mean error " << num(s, "mean_error_pct", "%.2f") << "%, error of the mean "
      << num(s, "error_of_mean_pct", "%.2f") << "%.</p>\n";
    warnings(o, *r);
  }
}

void diagnosisSection(std::ostringstream& o, const ordered_json& c) {
  o << "<h2>Sim-to-real gap diagnosis</h2>\n";
  stepNote(o, c, "diagnosis");
  const ordered_json* r = stepResult(c, "diagnosis");
  if (!r) return;
  o << "<p class=verdict>" << text((*r)["verdict"], "sentence") << "</p>\n";
  {
    Table t(o, {"stage", "measurements", "gap", "noise floor", "z", "gap?"});
    for (const auto& [stage, g] : (*r)["baseline"]["stages"].items())
      t.row({escapeHtml(stage), num(g, "measurements", "%.0f"), num(g, "gap", "%.4g"), num(g, "noise_floor", "%.4g"), num(g, "z", "%.3g"),
             g.value("significant", false) ? "<b>yes</b>" : "no"});
  }
  if ((*r)["baseline"].contains("location")) {
    const ordered_json& loc = (*r)["baseline"]["location"];
    o << "<p>Located: " << text(loc, "region") << "</p>\n";
    if (loc.contains("explained_at") && !text(loc, "explained_at").empty()) o << "<p>Explained at: " << text(loc, "explained_at") << "</p>\n";
  }
  {
    Table t(o, {"candidate effect", "parameter", "held-out shrink (%)", "significant", "support k<sub>r</sub> after"});
    // The single candidates, then the pairs tried when none closed the gap (their
    // parameters keyed "effect.parameter", each with its unit in "effects").
    std::vector<const ordered_json*> rows;
    for (const char* list : {"candidates", "pairs"})
      if (r->contains(list))
        for (const auto& cand : (*r)[list]) rows.push_back(&cand);
    for (const ordered_json* row : rows) {
      const ordered_json& cand = *row;
      std::string param;
      size_t k = 0;
      for (const auto& [key, v] : cand["parameters"].items()) {
        const std::string unit = cand.contains("effects") ? text(cand["effects"][k], "unit") : text(cand, "unit");
        param += (k++ ? "; " : "") + escapeHtml(key) + " = " + (v.is_number() ? fmt(v.get<double>()) : std::string("&ndash;")) + " " + unit;
      }
      std::string name = text(cand, "effect");
      if (cand.contains("channel")) name += " (" + text(cand, "channel") + ")";
      t.row({name, param, num(cand, "heldout_shrink_pct", "%.1f"), cand.value("significant", false) ? "<b>yes</b>" : "no",
             num(cand, "support_kr_after", "%.1f")});
    }
  }
  warnings(o, *r);  // fits that stopped at their iteration limit
}

}  // namespace

std::string campaignHtml(const ordered_json& c, const std::vector<ReportFigure>& figures) {
  std::ostringstream o;
  const ordered_json& sess = c["session"];
  o << "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>SpudLab campaign: " << text(sess, "name")
    << "</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:.2em .6em;text-align:right}"
       "td:first-child,th:first-child{text-align:left}th{background:#eee}.fail{color:#b00}.note{color:#666}"
       ".warn{color:#a60}.cmd{font-size:85%;color:#555}.verdict{font-size:120%;font-weight:bold}"
       "figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}</style></head><body>\n";
  o << "<h1>Campaign report: " << text(sess, "name") << "</h1>\n";
  if (c.contains("summary") && c["summary"].contains("sentence"))
    o << "<p class=verdict>" << text(c["summary"], "sentence") << "</p>\n";
  {
    Table t(o, {"item", "value"});
    t.row({"session folder", text(sess, "folder")});
    t.row({"session revision", num(sess, "revision", "%.0f")});
    t.row({"session.json FNV-1a 64", "<code>" + text(sess, "content_hash") + "</code>"});
    t.row({"software", "SpudLab " + text(c, "software_version")});
    t.row({"started (UTC)", text(c, "started_utc")});
    t.row({"seed", num(c["options"], "seed", "%.0f")});
    t.row({"elapsed", num(c, "elapsed_s", "%.1f") + " s"});
    t.row({"status", c.value("ok", false) ? "every step that applies ran" : "<span class=fail>some steps failed</span>"});
  }
  {
    Table t(o, {"step", "status", "time (s)", "command (to reproduce)"});
    for (const auto& s : c["steps"])
      t.row({text(s, "name"), s.value("status", "") == "failed" ? "<span class=fail>failed</span>" : text(s, "status"),
             num(s, "elapsed_s", "%.2f"), "<code>" + text(s, "command") + "</code>"});
  }
  staticSection(o, c);
  impactSection(o, c);
  calibrationSection(o, c);
  identificationSection(o, c);
  diagnosisSection(o, c);
  if (!figures.empty()) {
    o << "<h2>Figures</h2>\n";
    for (const ReportFigure& f : figures)
      o << "<figure><img src=\"" << escapeHtml(f.file) << "\" alt=\"" << escapeHtml(f.caption) << "\"><figcaption>"
        << escapeHtml(f.caption) << "</figcaption></figure>\n";
  }
  o << "</body></html>\n";
  return o.str();
}

}  // namespace spud::report
