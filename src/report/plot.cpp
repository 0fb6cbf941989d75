#include "seaload/report/plot.hpp"
#include "seaload/report/page.hpp"

#include <plplot/plstream.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <optional>
#include <cstdio>
#include <cstring>
#include <memory>

#include "report/plot_guard.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/report/page.hpp"

namespace fs = std::filesystem;

namespace seaload {

namespace detail {
static fs::path folder_to_remove;
void set_folder_to_remove_on_plot_failure(const fs::path& folder) { folder_to_remove = folder; }
}  // namespace detail

namespace {

int plot_exit_handler(const char* message) {
  std::fprintf(stderr, "seaload: plotting failed: %s\n", message);
  std::error_code ec;
  if (!detail::folder_to_remove.empty()) fs::remove_all(detail::folder_to_remove, ec);
  return 1;  // PLplot exits with this status: an internal failure
}

// A PNG of an RGBA image (PLplot's memcairo page), written by libpng at a low zlib level with the
// "sub" filter: plots are mostly flat colour, and cairo's own writer (the default level, every
// filter tried) took 0.3 s of a 2900 x 1400 page, most of a report's plotting time.
void write_png(const fs::path& file, int width, int height, const std::vector<unsigned char>& rgba) {
  FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) throw Error("cannot write " + file.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(out);
    throw Error("libpng failed writing " + file.string());
  }
  png_init_io(png, out);
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, rgba.data() + static_cast<size_t>(y) * width * 4);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(out) != 0) throw Error("cannot write " + file.string());
}

// PLplot asks on stdin for a device it does not know: only start one that it lists.
std::string cairo_device_for(const fs::path& file) {
  const std::string ext = lowercase_extension(file);
  std::string device = ext == "png" ? "pngcairo" : ext == "svg" ? "svgcairo" : "";
  if (device.empty()) throw InputError("plots are .png or .svg files, not '" + file.string() + "'");
  // plgDevs fills caller-owned arrays; n is their size on input, the device count on output.
  if (device == "pngcairo") device = "memcairo";  // drawn in memory, written by write_png
  std::vector<const char*> menu_store(256), name_store(256);
  const char** menu = menu_store.data();
  const char** names = name_store.data();
  int n = static_cast<int>(name_store.size());
  plgDevs(&menu, &names, &n);
  for (int i = 0; i < n; ++i)
    if (device == names[i]) return device;
  throw Error("the PLplot driver '" + device + "' is not installed (Debian package plplot-driver-cairo)");
}

struct View {
  int u, v;  // coordinate axes shown horizontally and vertically
  const char* title;
  const char* u_label;
  const char* v_label;
};

// A round tick interval (1, 2 or 5 times a power of ten) giving at most `ticks` intervals over `range`.
PLFLT tick_interval(PLFLT range, int ticks) {
  const PLFLT step = range / std::max(1, ticks), magnitude = std::pow(10.0, std::floor(std::log10(step)));
  for (PLFLT m : {1.0, 2.0, 5.0})
    if (m * magnitude >= step) return m * magnitude;
  return 10 * magnitude;
}

void draw_view(plstream& pls, const View& view, const std::vector<Polygon3>& wetted, const std::vector<Polygon3>& lid,
               const Vec3& lo, const Vec3& hi, PLFLT x0, PLFLT x1, PLFLT y0, PLFLT y1) {
  const Real pad_u = 0.04 * (hi[view.u] - lo[view.u]) + 1e-9, pad_v = 0.04 * (hi[view.v] - lo[view.v]) + 1e-9;
  const PLFLT umin = lo[view.u] - pad_u, umax = hi[view.u] + pad_u;
  const PLFLT vmin = lo[view.v] - pad_v, vmax = hi[view.v] + pad_v;
  pls.col0(1);
  pls.vpas(x0, x1, y0, y1, (vmax - vmin) / (umax - umin));  // equal scale on both axes
  pls.wind(umin, umax, vmin, vmax);
  // A flat view (the profile of a long hull) gets fewer vertical ticks, one per 35 pixels at most,
  // so their labels do not run into each other.
  PLFLT vx0, vx1, vy0, vy1, xp, yp;
  PLINT width, height, xoff, yoff;
  pls.gvpd(vx0, vx1, vy0, vy1);
  pls.gpage(xp, yp, width, height, xoff, yoff);
  const int vertical_ticks = static_cast<int>((vy1 - vy0) * height / 35);
  pls.box("bcnst", 0, 0, "bcnstv", vertical_ticks < 6 ? tick_interval(vmax - vmin, vertical_ticks) : 0, 0);
  pls.lab(view.u_label, view.v_label, view.title);
  auto draw = [&](const std::vector<Polygon3>& polys, int colour) {
    pls.col0(colour);
    std::vector<PLFLT> us, vs;
    for (const Polygon3& poly : polys) {
      us.clear();
      vs.clear();
      for (const Vec3& p : poly) us.push_back(p[view.u]), vs.push_back(p[view.v]);
      us.push_back(poly[0][view.u]);
      vs.push_back(poly[0][view.v]);
      pls.line(static_cast<PLINT>(us.size()), us.data(), vs.data());
    }
  };
  draw(wetted, 9);
  draw(lid, 10);
}

}  // namespace

namespace {

// One PLplot page written to `file`: the driver checked before it starts, the exit handler
// installed for its lifetime, white background, a colour palette for curves.
class PlotSession {
 public:
  PlotSession(const fs::path& file, int width, int height) : file_(file), width_(width), height_(height) {
    const std::string device = cairo_device_for(file);
    plsexit(plot_exit_handler);
    pls_ = std::make_unique<plstream>();
    pls_->sdev(device.c_str());
    if (device == "memcairo") {
      image_.assign(static_cast<size_t>(width) * height * 4, 255);  // white, opaque: memcairo draws over it
      pls_->smema(width, height, image_.data());
    } else {
      pls_->sfnam(file.c_str());
    }
    pls_->spage(0, 0, width, height, 0, 0);
    pls_->scolbg(255, 255, 255);
    pls_->scol0(1, 0, 0, 0);  // axes and text: black
    // Curve colours (Okabe-Ito, distinguishable with colour-blindness): indices 2..8.
    const int palette[7][3] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {86, 180, 233}, {230, 159, 0}, {90, 90, 90}};
    for (int i = 0; i < 7; ++i) pls_->scol0(2 + i, palette[i][0], palette[i][1], palette[i][2]);
    pls_->scol0(9, 31, 90, 166);    // wetted panels: blue
    pls_->scol0(10, 230, 120, 20);  // lid panels: orange
    pls_->init();
    pls_->adv(0);
  }
  // Ends the page and writes the file: call once the page is drawn (a destructor must not throw).
  void finish() {
    pls_.reset();  // closes the page (and writes an SVG)
    plsexit(nullptr);
    if (!image_.empty()) write_png(file_, width_, height_, image_);
  }
  ~PlotSession() {
    pls_.reset();
    plsexit(nullptr);
  }
  plstream& operator*() { return *pls_; }
  plstream* operator->() { return pls_.get(); }
  // The palette index of the curve at position i.
  static int curve_colour(const Curve& c, size_t i) { return 2 + (c.colour >= 0 ? c.colour % 7 : static_cast<int>(i % 7)); }

  // A legend in page coordinates: one short line and label per entry, stacked downwards from
  // (x, y) on a white box so it stays readable over the plot.
  struct Entry {
    int colour;  // PLplot colour index
    std::string text;
    int line_style = 1;
    int marker = 0;  // a symbol instead of a line
    Real marker_size = 1;
  };
  // A curve's points as symbols, or its line.
  void draw(const Curve& c, int colour) {
    pls_->col0(colour);
    if (c.marker > 0) {
      pls_->ssym(0, c.marker_size);
      pls_->poin(static_cast<PLINT>(c.x.size()), c.x.data(), c.y.data(), c.marker);
      pls_->ssym(0, 1.0);
      return;
    }
    pls_->width(2.5);
    pls_->lsty(c.line_style);
    pls_->line(static_cast<PLINT>(c.x.size()), c.x.data(), c.y.data());
    pls_->lsty(1);
    pls_->width(1.0);
  }
  // `text`: the page's text scale (spacing and box shrink with the characters).
  void legend(const std::vector<Entry>& entries, PLFLT x, PLFLT y, Real text = 1) {
    pls_->vpor(0.0, 1.0, 0.0, 1.0);
    pls_->wind(0.0, 1.0, 0.0, 1.0);
    size_t longest = 0;
    for (const auto& e : entries) longest = std::max(longest, e.text.size());
    const PLFLT step = 0.035 * text, width = (0.07 + 0.0085 * static_cast<PLFLT>(longest)) * text;
    PLFLT bx[4] = {x - 0.01, x + width, x + width, x - 0.01};
    PLFLT by[4] = {y + 0.02, y + 0.02, y - step * static_cast<PLFLT>(entries.size()) + 0.01, y - step * static_cast<PLFLT>(entries.size()) + 0.01};
    pls_->col0(0);
    pls_->fill(4, bx, by);
    pls_->col0(1);
    for (const Entry& e : entries) {
      Curve sample{"", {x, x + 0.04 * text}, {y, y}, 0, e.line_style, e.marker, e.marker_size};
      if (e.marker > 0) sample.x = {x + 0.02 * text}, sample.y = {y};
      draw(sample, e.colour);
      pls_->col0(1);
      pls_->ptex(x + 0.05 * text, y, 1.0, 0.0, 0.0, plot_text(e.text).c_str());
      y -= step;
    }
  }

 private:
  std::unique_ptr<plstream> pls_;
  fs::path file_;
  int width_, height_;
  std::vector<unsigned char> image_;  // memcairo's RGBA page
};

}  // namespace

void plot_mesh_views(const std::vector<Polygon3>& wetted, const std::vector<Polygon3>& lid, const std::string& title,
                     const fs::path& file) {
  if (wetted.empty()) throw InputError("no panels to plot");
  Vec3 lo = wetted[0][0], hi = lo;
  for (const auto* polys : {&wetted, &lid})
    for (const Polygon3& poly : *polys)
      for (const Vec3& p : poly) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  PlotSession pls(file, 1600, 1200);
  pls->schr(0, 0.75);
  pls->width(1.0);
  draw_view(*pls, {0, 1, "Plan view (from above)", "x (m)", "y (m)"}, wetted, lid, lo, hi, 0.07, 0.97, 0.54, 0.88);
  draw_view(*pls, {0, 2, "Profile (from port)", "x (m)", "z (m)"}, wetted, lid, lo, hi, 0.09, 0.62, 0.12, 0.44);
  draw_view(*pls, {1, 2, "Body plan (from ahead)", "y (m)", "z (m)"}, wetted, lid, lo, hi, 0.72, 0.97, 0.12, 0.44);
  pls->vpor(0.0, 1.0, 0.0, 1.0);
  pls->wind(0.0, 1.0, 0.0, 1.0);
  pls->col0(1);
  pls->schr(0, 1.1);
  pls->ptex(0.5, 0.955, 1.0, 0.0, 0.5, plot_text(title).c_str());
  pls->schr(0, 0.75);
  std::vector<PlotSession::Entry> entries = {{9, "wetted panels"}};
  if (!lid.empty()) entries.push_back({10, "lid (interior free-surface) panels"});
  pls.legend(entries, 0.40, 0.065);
  pls.finish();
}

namespace {

// One frame of line plots in the viewport (x0, x1, y0, y1) with a grid, labels and a legend at
// (legend_x, legend_y) in page coordinates (none when legend_x < 0); the y range from y_min (or 0 when
// y_min is not given) to the largest value with a margin; `text` scales the characters (which
// PLplot sizes by the page's height).
void draw_frame(PlotSession& pls, const std::vector<Curve>& curves, const PlotLabels& labels, const std::array<PLFLT, 4>& viewport,
                std::optional<std::pair<Real, Real>> y_range, PLFLT legend_x, PLFLT legend_y, Real text = 1) {
  if (curves.empty()) throw InputError("no curves to plot");
  Real xmin = 1e300, xmax = -1e300, ymax = 0;
  for (const Curve& c : curves)
    for (size_t i = 0; i < c.x.size(); ++i) {
      xmin = std::min(xmin, c.x[i]);
      xmax = std::max(xmax, c.x[i]);
      ymax = std::max(ymax, c.y[i]);
    }
  if (!(ymax > 0)) ymax = 1;
  const auto [y0, y1] = y_range ? *y_range : std::pair<Real, Real>{0.0, labels.y_headroom * ymax};
  // Points drawn as symbols stay clear of the frame.
  if (std::any_of(curves.begin(), curves.end(), [](const Curve& c) { return c.marker > 0; })) {
    const Real pad = 0.02 * std::max<Real>(xmax - xmin, 1e-9);
    xmin -= pad;
    xmax += pad;
  }
  pls->schr(0, 0.9 * text);
  pls->col0(1);
  pls->vpor(viewport[0], viewport[1], viewport[2], viewport[3]);
  pls->wind(xmin, xmax, y0, y1);
  pls->scol0(12, 210, 210, 210);  // light grey grid under the curves
  pls->col0(12);
  pls->box("g", 0, 0, "g", 0, 0);
  pls->col0(1);
  pls->box("bcnst", 0, 0, "bcnstv", 0, 0);
  pls->lab(plot_text(labels.x_label).c_str(), plot_text(labels.y_label).c_str(), plot_text(labels.title).c_str());
  std::vector<PlotSession::Entry> entries;
  for (size_t i = 0; i < curves.size(); ++i) {
    const int colour = PlotSession::curve_colour(curves[i], i);
    pls.draw(curves[i], colour);
    entries.push_back({colour, curves[i].label, curves[i].line_style, curves[i].marker, curves[i].marker_size});
  }
  pls->schr(0, 0.7 * text);
  if (legend_x >= 0) pls.legend(entries, legend_x, legend_y, text);
}

}  // namespace

void plot_curves(const std::vector<Curve>& curves, const PlotLabels& labels, const fs::path& file) {
  PlotSession pls(file, 1400, 900);
  draw_frame(pls, curves, labels, {0.10, 0.95, 0.18, 0.90}, std::nullopt, 0.56, 0.86);
  pls.finish();
}

void plot_amplitude_and_phase(const std::vector<TransferFunctionAxis>& columns, const std::string& title, const std::string& y_label,
                              const fs::path& file, const std::vector<Curve>& legend) {
  if (columns.empty()) throw InputError("no transfer function to plot");
  const int n = static_cast<int>(columns.size());
  // The frames on the left 75 % of the page, the legend in the margin on the right (clear of the curves).
  PlotSession pls(file, 1000 * n + 900, 1400);
  for (int c = 0; c < n; ++c) {
    const PLFLT width = 0.72 / n, x0 = 0.075 + c * width, x1 = x0 + width - 0.1;
    draw_frame(pls, columns[c].amplitude, {"", "", y_label}, {x0, x1, 0.57, 0.89}, std::nullopt, legend.empty() && c == n - 1 ? 0.725 : -1, 0.875);
    draw_frame(pls, columns[c].phase_deg, {"", columns[c].x_label, "phase (deg)"}, {x0, x1, 0.13, 0.45},
               std::pair<Real, Real>{-180.0, 180.0}, -1, 0);
  }
  if (!legend.empty()) {
    std::vector<PlotSession::Entry> entries;
    for (size_t i = 0; i < legend.size(); ++i)
      entries.push_back({legend[i].colour < 0 ? 1 : PlotSession::curve_colour(legend[i], i), legend[i].label, legend[i].line_style});
    pls.legend(entries, 0.725, 0.875);
  }
  pls->vpor(0.0, 1.0, 0.0, 1.0);
  pls->wind(0.0, 1.0, 0.0, 1.0);
  pls->schr(0, 1.0);
  pls->col0(1);
  pls->ptex(0.5, 0.95, 1.0, 0.0, 0.5, plot_text(title).c_str());
  pls.finish();
}

void plot_curve_panels(const std::vector<CurvePanel>& panels, int columns, const std::string& title, const std::vector<Curve>& legend,
                       const fs::path& file) {
  if (panels.empty()) throw InputError("no panels to plot");
  const int n = static_cast<int>(panels.size()), across = std::clamp(columns, 1, n), down = (n + across - 1) / across;
  // Each frame about as large as plot_amplitude_and_phase's, its text as large on the page.
  const int width = 1000 * across + 800, height = 700 * down + 200;
  const Real text = std::min<Real>(1, 1400.0 / height);
  PlotSession pls(file, width, height);
  // Rows below a title band of 130 px; in each row the frame leaves room for its title above and
  // its x label below; the frames on the left 78 % of the page, the legend right of them.
  const PLFLT band = 130.0 / height, row = (1 - band - 20.0 / height) / down, column = 0.78 / across;
  for (int k = 0; k < n; ++k) {
    const int r = k / across, c = k % across;
    const PLFLT top = 1 - band - r * row, x0 = 0.06 + c * column;
    draw_frame(pls, panels[k].curves, panels[k].labels, {x0, x0 + column - 0.05, top - 0.78 * row, top - 0.12 * row}, std::nullopt, -1, 0,
               text);
  }
  std::vector<PlotSession::Entry> entries;
  for (size_t i = 0; i < legend.size(); ++i)
    entries.push_back({legend[i].colour < 0 ? 1 : PlotSession::curve_colour(legend[i], i), legend[i].label, legend[i].line_style});
  pls->schr(0, 0.7 * text);
  if (!entries.empty()) pls.legend(entries, 0.85, 1 - band, text);
  pls->vpor(0.0, 1.0, 0.0, 1.0);
  pls->wind(0.0, 1.0, 0.0, 1.0);
  pls->schr(0, 1.0 * text);
  pls->col0(1);
  pls->ptex(0.5, 1 - 0.55 * band, 1.0, 0.0, 0.5, plot_text(title).c_str());
  pls.finish();
}

namespace {

// A polar plot's point of heading beta at radius r: the angle 180 - beta from the top, clockwise
// (head seas up, 90 deg, waves from starboard, to the right).
std::pair<PLFLT, PLFLT> polar_point(Real beta_deg, Real r) {
  const Real a = (180 - beta_deg) * pi / 180;
  return {r * std::sin(a), r * std::cos(a)};
}

// The heading labels every 30 deg round a polar plot of radius `outer`.
void polar_heading_labels(PlotSession& pls, Real outer) {
  for (int beta = 0; beta < 360; beta += 30) {
    const auto [lx, ly] = polar_point(beta, 1.1 * outer);
    const std::string label = std::to_string(beta) + (beta == 180 ? "° head" : beta == 0 ? "° following" : "°");
    pls->ptex(lx, ly, 1.0, 0.0, 0.5, plot_text(label).c_str());
  }
}

}  // namespace

void plot_polar(const std::vector<Curve>& curves, const std::string& title, const std::string& radius_label, bool mirror,
                const fs::path& file) {
  if (curves.empty()) throw InputError("no curves to plot");
  Real largest = 0;
  for (const Curve& c : curves)
    for (Real r : c.y) largest = std::max(largest, r);
  if (!(largest > 0)) largest = 1;
  const Real ring = tick_interval(largest, 4), outer = ring * std::ceil(largest / ring);
  PlotSession pls(file, 2000, 1100);
  pls->vpas(0.03, 0.50, 0.06, 0.90, 1.0);
  pls->wind(-1.25 * outer, 1.25 * outer, -1.25 * outer, 1.25 * outer);
  pls->scol0(12, 200, 200, 200);
  pls->col0(12);
  pls->width(1.0);
  for (Real r = ring; r <= outer * (1 + 1e-9); r += ring) {
    std::vector<PLFLT> x, y;
    for (int k = 0; k <= 360; k += 2) {
      const auto [px, py] = polar_point(k, r);
      x.push_back(px), y.push_back(py);
    }
    pls->line(static_cast<PLINT>(x.size()), x.data(), y.data());
  }
  pls->schr(0, 0.75);
  for (int beta = 0; beta < 360; beta += 30) {
    const auto [px, py] = polar_point(beta, outer);
    const PLFLT x[2] = {0, px}, y[2] = {0, py};
    pls->line(2, x, y);
  }
  pls->col0(1);
  polar_heading_labels(pls, outer);
  for (Real r = ring; r <= outer * (1 + 1e-9); r += ring) {
    const auto [px, py] = polar_point(172, r);
    pls->ptex(px, py, 1.0, 0.0, 0.0, plot_text(format_number(r, 3)).c_str());
  }
  std::vector<PlotSession::Entry> entries;
  for (size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    Curve drawn = c;
    drawn.x.clear(), drawn.y.clear();
    for (size_t k = 0; k < c.x.size(); ++k) {
      const auto [px, py] = polar_point(c.x[k], c.y[k]);
      drawn.x.push_back(px), drawn.y.push_back(py);
    }
    const int colour = PlotSession::curve_colour(c, i);
    pls.draw(drawn, colour);
    if (mirror) {
      for (size_t k = 0; k < drawn.x.size(); ++k) drawn.x[k] = -drawn.x[k];
      pls.draw(drawn, colour);
    }
    entries.push_back({colour, c.label, c.line_style, c.marker, c.marker_size});
  }
  pls->schr(0, 0.75);
  pls.legend(entries, 0.53, 0.80);
  pls->vpor(0.0, 1.0, 0.0, 1.0);
  pls->wind(0.0, 1.0, 0.0, 1.0);
  pls->col0(1);
  pls->schr(0, 0.9);
  pls->ptex(0.5, 0.95, 1.0, 0.0, 0.5, plot_text(title).c_str());
  pls->schr(0, 0.75);
  pls->ptex(0.53, 0.86, 1.0, 0.0, 0.0, plot_text("radius: " + radius_label).c_str());
  pls.finish();
}

void plot_polar_chart(const PolarChart& c, const fs::path& file) {
  const size_t nh = c.heading_deg.size(), nv = c.speed_kn.size();
  if (nh < 2 || nv < 1 || c.value.size() != nv) throw InputError("polar chart: the values need a speed x heading grid, two headings at least");
  // Headings: cells between the midpoints of the grid's headings. Speeds: one ring each, of equal
  // width in order outwards round a small hole (a ring for the lowest speed too, so each
  // (speed, heading) cell is as large as any other; the rings are labelled with their speeds).
  std::vector<Real> heading_edges{std::max(0.0, c.heading_deg.front() - 0.5 * (c.heading_deg[1] - c.heading_deg[0]))};
  for (size_t k = 0; k + 1 < nh; ++k) heading_edges.push_back(0.5 * (c.heading_deg[k] + c.heading_deg[k + 1]));
  heading_edges.push_back(std::min(c.heading_deg.back() + 0.5 * (c.heading_deg.back() - c.heading_deg[nh - 2]), c.mirror ? 180.0 : 360.0));
  const Real hole = 0.4;
  std::vector<Real> ve;
  for (size_t s = 0; s <= nv; ++s) ve.push_back(hole + static_cast<Real>(s));
  const Real outer = ve.back();
  PlotSession pls(file, 2000, 1150);
  pls->vpas(0.03, 0.52, 0.05, 0.90, 1.0);
  pls->wind(-1.22 * outer, 1.22 * outer, -1.22 * outer, 1.22 * outer);
  // Red-amber-green (colour map 1), reversed when low values are good.
  const PLFLT position[3] = {0.0, 0.5, 1.0}, red[3] = {0.84, 0.98, 0.18}, green[3] = {0.19, 0.82, 0.63}, blue[3] = {0.15, 0.35, 0.32};
  pls->scmap1l(true, 3, position, red, green, blue, nullptr);
  const Real span = c.value_max > c.value_min ? c.value_max - c.value_min : 1;
  auto level = [&](Real v) {
    const Real t = std::clamp((v - c.value_min) / span, 0.0, 1.0);
    return c.high_is_good ? t : 1 - t;
  };
  for (int side = 0; side < (c.mirror ? 2 : 1); ++side)
    for (size_t s = 0; s < nv; ++s)
      for (size_t h = 0; h < nh; ++h) {
        std::vector<PLFLT> x, y;
        const Real b0 = heading_edges[h], b1 = heading_edges[h + 1];
        const int steps = std::max(2, static_cast<int>(std::ceil((b1 - b0) / 2)));
        for (int k = 0; k <= steps; ++k) {
          const auto [px, py] = polar_point(b0 + (b1 - b0) * k / steps, ve[s + 1]);
          x.push_back(side ? -px : px), y.push_back(py);
        }
        for (int k = steps; k >= 0; --k) {
          const auto [px, py] = polar_point(b0 + (b1 - b0) * k / steps, ve[s]);
          x.push_back(side ? -px : px), y.push_back(py);
        }
        pls->col1(level(c.value[s][h]));
        pls->fill(static_cast<PLINT>(x.size()), x.data(), y.data());
        pls->col0(1);
        pls->width(0.5);
        x.push_back(x.front()), y.push_back(y.front());
        pls->line(static_cast<PLINT>(x.size()), x.data(), y.data());
        pls->width(1.0);
        const int mark = s < c.cell_mark.size() && h < c.cell_mark[s].size() ? c.cell_mark[s][h] : 0;
        if (mark > 0) {
          const auto [px, py] = polar_point(c.heading_deg[h], 0.5 * (ve[s] + ve[s + 1]));
          pls->schr(0, 0.55);
          pls->ptex(side ? -px : px, py - 0.012 * outer, 1.0, 0.0, 0.5, std::to_string(mark).c_str());
        }
      }
  pls->col0(1);
  pls->schr(0, 0.75);
  polar_heading_labels(pls, outer);
  // The colour scale, the marks' notes and the title.
  pls->vpor(0.56, 0.58, 0.12, 0.82);
  pls->wind(0, 1, c.value_min, c.value_min + span);
  for (int k = 0; k < 100; ++k) {
    const PLFLT y0 = c.value_min + span * k / 100, y1 = c.value_min + span * (k + 1) / 100, bx[4] = {0, 1, 1, 0}, by[4] = {y0, y0, y1, y1};
    pls->col1(level(0.5 * (y0 + y1)));
    pls->fill(4, bx, by);
  }
  pls->col0(1);
  pls->schr(0, 0.7);
  pls->box("bc", 0, 0, "bcmstv", 0, 0);
  pls->mtex("r", 5.0, 0.5, 0.5, plot_text(c.value_label).c_str());
  pls->vpor(0.0, 1.0, 0.0, 1.0);
  pls->wind(0.0, 1.0, 0.0, 1.0);
  // The rings' speeds and the marks' notes, the font reduced for long notes so they fit the page
  // (about 0.0068 of its width per character at size 0.6).
  std::string rings = "rings outwards: ";
  for (size_t s = 0; s < nv; ++s) rings += (s ? ", " : "") + format_number(c.speed_kn[s], 3) + " kn";
  std::vector<std::string> notes{rings, ""};
  for (size_t k = 0; k < c.mark_notes.size(); ++k) notes.push_back(std::to_string(k + 1) + ": " + c.mark_notes[k]);
  size_t longest = 0;
  for (const std::string& n : notes) longest = std::max(longest, n.size());
  const Real size = std::min(0.6, 0.6 * 0.34 / (0.0068 * static_cast<Real>(std::max<size_t>(longest, 1))));
  pls->schr(0, size);
  for (size_t k = 0; k < notes.size(); ++k)
    pls->ptex(0.645, 0.82 - 0.035 * static_cast<Real>(k), 1.0, 0.0, 0.0, plot_text(notes[k]).c_str());
  pls->schr(0, 0.9);
  pls->ptex(0.5, 0.95, 1.0, 0.0, 0.5, plot_text(c.title).c_str());
  pls.finish();
}

void plot_map(const MapPlot& m, const fs::path& file) {
  const size_t nx = m.period.size(), ny = m.hs.size();
  if (nx < 2 || ny < 2 || m.value.size() != ny) throw InputError("map plot: the values need a grid of at least 2 x 2");
  Real top = 0;
  for (const auto& row : m.value)
    for (Real v : row) top = std::max(top, v);
  if (!(top > 0)) top = 1;
  PlotSession pls(file, 2000, 1050);
  pls->vpor(0.08, 0.63, 0.11, 0.88);
  pls->wind(m.period.front(), m.period.back(), m.hs.front(), m.hs.back());
  // Cells shaded on a white-to-blue-to-red scale (colour map 1), each around its grid point.
  const PLFLT position[3] = {0.0, 0.5, 1.0}, red[3] = {1.0, 0.25, 0.85}, green[3] = {1.0, 0.55, 0.15}, blue[3] = {1.0, 0.85, 0.1};
  pls->scmap1l(true, 3, position, red, green, blue, nullptr);
  auto edge = [](const std::vector<Real>& g, size_t k) {
    return k == 0 ? g.front() : k == g.size() ? g.back() : 0.5 * (g[k - 1] + g[k]);
  };
  for (size_t i = 0; i < ny; ++i)
    for (size_t j = 0; j < nx; ++j) {
      const PLFLT x0 = edge(m.period, j), x1 = edge(m.period, j + 1), y0 = edge(m.hs, i), y1 = edge(m.hs, i + 1);
      const PLFLT bx[4] = {x0, x1, x1, x0}, by[4] = {y0, y0, y1, y1};
      pls->col1(std::clamp(m.value[i][j] / top, 0.0, 1.0));
      pls->fill(4, bx, by);
    }
  // Contour lines at round levels, labelled.
  const Real step = tick_interval(top, 8);
  std::vector<PLFLT> levels;
  for (Real l = step; l < top; l += step) levels.push_back(l);
  std::vector<std::vector<PLFLT>> by_column(nx, std::vector<PLFLT>(ny));
  std::vector<PLFLT*> rows(nx);
  for (size_t j = 0; j < nx; ++j) {
    for (size_t i = 0; i < ny; ++i) by_column[j][i] = m.value[i][j];
    rows[j] = by_column[j].data();
  }
  std::vector<PLFLT> xg(m.period.begin(), m.period.end()), yg(m.hs.begin(), m.hs.end());
  PLcGrid grid{xg.data(), yg.data(), nullptr, static_cast<PLINT>(nx), static_cast<PLINT>(ny), 0};
  pls->col0(1);
  pls->width(1.5);
  pls->schr(0, 0.55);
  pls->setcontlabelformat(4, 3);
  pls->setcontlabelparam(0.006, 0.45, 0.25, 1);
  if (!levels.empty())
    pls->cont(rows.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), 1, static_cast<PLINT>(nx), 1, static_cast<PLINT>(ny),
              levels.data(), static_cast<PLINT>(levels.size()), plcallback::tr1, &grid);
  pls->setcontlabelparam(0.006, 0.45, 0.25, 0);
  pls->width(1.0);
  // The scatter diagram's counts in their cells.
  pls->schr(0, 0.5);
  pls->col0(1);
  for (size_t i = 0; i + 1 < m.scatter_hs_edges.size() && i < m.scatter_counts.size(); ++i)
    for (size_t j = 0; j + 1 < m.scatter_period_edges.size() && j < m.scatter_counts[i].size(); ++j) {
      const Real c = m.scatter_counts[i][j];
      const Real x = 0.5 * (m.scatter_period_edges[j] + m.scatter_period_edges[j + 1]), y = 0.5 * (m.scatter_hs_edges[i] + m.scatter_hs_edges[i + 1]);
      if (c > 0 && x > m.period.front() && x < m.period.back() && y > m.hs.front() && y < m.hs.back())
        pls->ptex(x, y, 1.0, 0.0, 0.5, format_number(c, 4).c_str());
    }
  std::vector<PlotSession::Entry> entries;
  for (size_t i = 0; i < m.overlays.size(); ++i) {
    const int colour = PlotSession::curve_colour(m.overlays[i], i + 1);
    pls.draw(m.overlays[i], colour);
    entries.push_back({colour, m.overlays[i].label, m.overlays[i].line_style, m.overlays[i].marker, m.overlays[i].marker_size});
  }
  pls->schr(0, 0.9);
  pls->col0(1);
  pls->box("bcnst", 0, 0, "bcnstv", 0, 0);
  pls->lab(plot_text(m.labels.x_label).c_str(), plot_text(m.labels.y_label).c_str(), "");
  // The colour scale beside the map.
  pls->vpor(0.66, 0.68, 0.11, 0.88);
  pls->wind(0, 1, 0, top);
  for (int k = 0; k < 100; ++k) {
    const PLFLT y0 = top * k / 100, y1 = top * (k + 1) / 100, bx[4] = {0, 1, 1, 0}, by[4] = {y0, y0, y1, y1};
    pls->col1((k + 0.5) / 100);
    pls->fill(4, bx, by);
  }
  pls->col0(1);
  pls->schr(0, 0.7);
  pls->box("bc", 0, 0, "bcmstv", 0, 0);
  pls->mtex("r", 5.0, 0.5, 0.5, plot_text(m.value_label).c_str());
  if (!entries.empty()) pls.legend(entries, 0.75, 0.86);
  pls->vpor(0.0, 1.0, 0.0, 1.0);
  pls->wind(0.0, 1.0, 0.0, 1.0);
  pls->col0(1);
  pls->schr(0, 0.9);
  pls->ptex(0.5, 0.95, 1.0, 0.0, 0.5, plot_text(m.labels.title).c_str());
  pls.finish();
}

void plot_scatter_diagram(const ScatterPlot& sp, const fs::path& file) {
  const auto& he = sp.hs_edges;
  const auto& te = sp.period_edges;
  if (he.size() < 2 || te.size() < 2 || sp.counts.size() + 1 != he.size()) throw InputError("scatter plot: inconsistent classes");
  Real hs_top = he.back();
  for (const Curve& c : sp.overlays)
    for (Real y : c.y) hs_top = std::max(hs_top, y);
  Real t_top = te.back();
  for (const Curve& c : sp.overlays)
    for (Real x : c.x) t_top = std::max(t_top, x);
  Real max_count = 0;
  for (const auto& row : sp.counts)
    for (Real v : row) max_count = std::max(max_count, v);
  PlotSession pls(file, sp.legend_beside ? 2200 : 1500, 1200);
  pls->schr(0, 0.85);
  pls->col0(1);
  pls->vpor(sp.legend_beside ? 0.08 : 0.09, sp.legend_beside ? 0.64 : 0.96, 0.14, 0.91);
  pls->wind(te.front(), 1.02 * t_top, he.front(), 1.02 * hs_top);
  // Cells: grey level by log occurrence, the count printed in each non-empty cell.
  pls->scol0(11, 255, 255, 255);
  for (size_t i = 0; i + 1 < he.size(); ++i)
    for (size_t j = 0; j + 1 < te.size(); ++j) {
      const Real v = sp.counts[i][j];
      if (!(v > 0)) continue;
      const Real level = max_count > 0 ? std::log10(1 + v) / std::log10(1 + max_count) : 0;
      const int g = static_cast<int>(245 - 140 * level);
      pls->scol0(11, g, g + 5 > 255 ? 255 : g + 5, 255);
      pls->col0(11);
      PLFLT x[4] = {te[j], te[j + 1], te[j + 1], te[j]}, y[4] = {he[i], he[i], he[i + 1], he[i + 1]};
      pls->fill(4, x, y);
      char text[32];
      std::snprintf(text, sizeof text, v >= 10 ? "%.0f" : "%.1f", v);
      pls->col0(1);
      pls->schr(0, 0.45);
      pls->ptex(0.5 * (te[j] + te[j + 1]), 0.5 * (he[i] + he[i + 1]) - 0.15 * (he[i + 1] - he[i]), 1.0, 0.0, 0.5, text);
    }
  pls->schr(0, 0.85);
  pls->col0(1);
  pls->box("bcnst", 0, 0, "bcnstv", 0, 0);
  pls->lab(plot_text(sp.labels.x_label).c_str(), plot_text(sp.labels.y_label).c_str(), plot_text(sp.labels.title).c_str());
  std::vector<PlotSession::Entry> entries;
  for (size_t i = 0; i < sp.overlays.size(); ++i) {
    const Curve& c = sp.overlays[i];
    const int colour = PlotSession::curve_colour(c, i + 1);
    pls.draw(c, colour);
    entries.push_back({colour, c.label, c.line_style, c.marker, c.marker_size});
  }
  pls->schr(0, sp.legend_beside ? 0.6 : 0.7);
  if (!entries.empty()) pls.legend(entries, sp.legend_beside ? 0.66 : 0.12, sp.legend_beside ? 0.91 : 0.87);
  pls.finish();
}

}  // namespace seaload
