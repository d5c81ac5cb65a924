#pragma once
// The campaign report as a PDF (issue 9: "HTML report and PDF via Qt's PDF writer"): the
// same HTML laid out by QTextDocument on A4 pages through QPdfWriter, figures included
// (their paths resolve against the report folder). The bytes are produced in memory and
// written atomically, so a kill never leaves half a PDF. Needs a QGuiApplication (fonts).
#include <filesystem>
#include <string>

namespace spud::report {

// Renders `html` (whose relative image paths are relative to `folder`) to folder/pdfName.
void writeReportPdf(const std::string& html, const std::filesystem::path& folder, const std::string& pdfName,
                    const std::string& title);

}  // namespace spud::report
