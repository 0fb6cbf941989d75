// The report's HTML page: stages hand it headings, paragraphs, tables and figures; it escapes
// text, renders units and writes the page (atomically).
//
// Labels and units are written once in a small markup that both the plots and the page render:
// "^" followed by digits or a minus sign is a superscript ("m/s^2/m", "m^3", "s^-1"); '#' and
// every other character are literal (Unicode such as ω or λ included). PLplot gets "#u2#d", the
// page "²".
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace seaload {

// Text made safe for HTML.
std::string html_escape(const std::string& text);
// Label markup as PLplot text (its escapes: '#' doubled, superscripts as #u..#d).
std::string plot_text(const std::string& label);
// Label markup as HTML (escaped, superscripts as Unicode superscript characters).
std::string html_label(const std::string& label);

// A piece of HTML that is already safe (links, entities, markup); plain strings are escaped.
struct Html {
  std::string markup;
};
Html html_link(const std::string& href, const std::string& text);
Html html_code(const std::string& text);
// The concatenation of pieces, plain text escaped.
class HtmlText {
 public:
  HtmlText() = default;
  HtmlText(const std::string& text) : markup_(html_escape(text)) {}  // NOLINT: plain text converts
  HtmlText(const char* text) : HtmlText(std::string(text)) {}       // NOLINT
  HtmlText(const Html& html) : markup_(html.markup) {}              // NOLINT
  HtmlText& operator<<(const HtmlText& more) {
    markup_ += more.markup_;
    return *this;
  }
  const std::string& markup() const { return markup_; }

 private:
  std::string markup_;
};

// A column of a table: its name and unit (label markup; empty: none), shown as "name (unit)".
struct Column {
  std::string name, unit;
};
struct Table {
  std::vector<Column> columns;
  std::vector<std::vector<HtmlText>> rows;
};

class ReportPage {
 public:
  explicit ReportPage(std::string title);
  void heading(const std::string& text, int level = 2);  // level 2 or 3
  void paragraph(const HtmlText& text);
  void table(const Table& table);
  void figure(const std::string& file, const std::string& description);  // an image of the report folder
  // Another page's sections (its title left out) after this one's.
  void append(const ReportPage& other) { body_ += other.body_; }
  std::string html() const;  // the whole page
  void write(const std::filesystem::path& file) const;

 private:
  std::string title_, body_;
};

// A number with `digits` significant digits, as tables show it.
std::string format_number(double value, int digits = 6);

}  // namespace seaload
