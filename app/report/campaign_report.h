#pragma once
// The campaign report: one self-contained HTML page (figures as PNG files beside it) with
// every step's tables, the figures, the software version, the session's revision and
// content hash, the seeds and the command line of each step, so a result can be
// reproduced. Written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spud::report {

struct ReportFigure {
  std::string file;     // relative to the report folder
  std::string caption;
};

// The HTML text of the report for a campaign document (see app/cli/commands/campaign.cpp).
std::string campaignHtml(const nlohmann::ordered_json& campaign, const std::vector<ReportFigure>& figures);

// HTML-escaped text (& < > " ').
std::string escapeHtml(const std::string& text);

}  // namespace spud::report
