#include "seaload/report/page.hpp"

#include <cctype>
#include <iomanip>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"

namespace seaload {

namespace {

// The superscript run starting at label[i] after a '^' (digits and one leading minus), or "".
std::string superscript_at(const std::string& label, size_t i) {
  size_t j = i;
  if (j < label.size() && label[j] == '-') ++j;
  while (j < label.size() && std::isdigit(static_cast<unsigned char>(label[j]))) ++j;
  const std::string run = label.substr(i, j - i);
  return run == "-" ? "" : run;
}

const char* unicode_superscript(char c) {
  static const char* digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  return c == '-' ? "⁻" : digits[c - '0'];
}

// Walks the markup: literal text through `text`, superscript runs through `super`.
template <class Text, class Super>
std::string render(const std::string& label, Text text, Super super) {
  std::string out;
  for (size_t i = 0; i < label.size(); ++i) {
    if (label[i] == '^') {
      const std::string run = superscript_at(label, i + 1);
      if (!run.empty()) {
        out += super(run);
        i += run.size();
        continue;
      }
    }
    out += text(label[i]);
  }
  return out;
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string plot_text(const std::string& label) {
  return render(
      label, [](char c) { return c == '#' ? std::string("##") : std::string(1, c); },
      [](const std::string& run) { return "#u" + run + "#d"; });
}

std::string html_label(const std::string& label) {
  return render(
      label, [](char c) { return html_escape(std::string(1, c)); },
      [](const std::string& run) {
        std::string s;
        for (char c : run) s += unicode_superscript(c);
        return s;
      });
}

Html html_link(const std::string& href, const std::string& text) {
  return {"<a href=\"" + html_escape(href) + "\">" + html_escape(text) + "</a>"};
}

Html html_code(const std::string& text) { return {"<code>" + html_escape(text) + "</code>"}; }

ReportPage::ReportPage(std::string title) : title_(std::move(title)) {}

void ReportPage::heading(const std::string& text, int level) {
  if (level != 2 && level != 3) throw Error("report headings are of level 2 or 3");
  const std::string tag = "h" + std::to_string(level);
  body_ += "<" + tag + ">" + html_escape(text) + "</" + tag + ">\n";
}

void ReportPage::paragraph(const HtmlText& text) { body_ += "<p>" + text.markup() + "</p>\n"; }

void ReportPage::table(const Table& t) {
  body_ += "<table><tr>";
  for (const Column& c : t.columns) body_ += "<th>" + html_escape(c.name) + (c.unit.empty() ? "" : " (" + html_label(c.unit) + ")") + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : t.rows) {
    if (row.size() != t.columns.size()) throw Error("a report table row has " + std::to_string(row.size()) + " cells for " +
                                                    std::to_string(t.columns.size()) + " columns");
    body_ += "<tr>";
    for (const HtmlText& cell : row) body_ += "<td>" + cell.markup() + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void ReportPage::figure(const std::string& file, const std::string& description) {
  body_ += "<img src=\"" + html_escape(file) + "\" alt=\"" + html_escape(description) + "\">\n";
}

std::string ReportPage::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>seaload: " + html_escape(title_) +
         "</title>\n<style>body{font-family:DejaVu Sans,sans-serif;max-width:1100px;margin:2em auto;}"
         "table{border-collapse:collapse;margin-bottom:1em}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
         "td:first-child{text-align:left}img{max-width:100%}</style></head><body>\n<h1>" +
         html_escape(title_) + "</h1>\n" + body_ + "</body></html>\n";
}

void ReportPage::write(const std::filesystem::path& file) const {
  write_file_atomically(file, [&](std::ostream& out) { out << html(); });
}

std::string format_number(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace seaload
