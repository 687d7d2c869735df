#include "pilco/report/html_report.hpp"

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/report/web_assets.hpp"

namespace pilco {

namespace {

std::string htmlEscaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      default: out += c;
    }
  }
  return out;
}

/// A script element's text may not contain "</script" (it would end the element early).
void appendScript(std::string& page, std::string_view name, std::string_view script) {
  for (std::size_t at = script.find("</"); at != std::string_view::npos; at = script.find("</", at + 2)) {
    std::string_view rest = script.substr(at + 2, 6);
    std::string lower(rest);
    for (char& c : lower) c = static_cast<char>(c | 0x20);
    if (lower == "script") throw InvalidArgument("report: the embedded " + std::string(name) + " holds </script");
  }
  page += "<script>";
  page += script;
  page += "</script>\n";
}

}  // namespace

std::string reportHtml(std::string_view data) {
  std::string page;
  page.reserve(1 << 21);
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<meta name=\"generator\" content=\"pilco report\">\n<title>pilco report</title>\n<style>\n";
  page += reportStyle();
  page += "</style>\n";
  for (const WebLibrary& library : webLibraries()) appendScript(page, library.name, library.script);
  // The data are JSON whose strings cannot end the element (json_writer.hpp).
  page += "<script type=\"application/json\" id=\"pilco-data\">";
  page += data;
  page += "</script>\n</head>\n<body>\n<main id=\"report\"><p class=\"loading\">Drawing the report...</p></main>\n";
  page += "<footer><details><summary>Licences of the embedded libraries</summary>\n";
  for (const WebLibrary& library : webLibraries()) {
    page += "<h3>" + std::string(library.name) + " " + std::string(library.version) + " (" +
            std::string(library.licenceName) + ")</h3>\n<pre>";
    page += htmlEscaped(library.licence);
    page += "</pre>\n";
  }
  page += "</details></footer>\n";
  appendScript(page, "report script", reportScript());
  page += "</body>\n</html>\n";
  return page;
}

void writeReport(const ReportSource& source, const std::filesystem::path& out) {
  writeFileAtomically(out, reportHtml(reportData(source)));
}

}  // namespace pilco
