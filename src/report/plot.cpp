#include "seaload/report/plot.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include "report/plot_guard.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"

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

// PLplot asks on stdin for a device it does not know: only start one that it lists.
std::string cairo_device_for(const fs::path& file) {
  const std::string ext = lowercase_extension(file);
  const std::string device = ext == "png" ? "pngcairo" : ext == "svg" ? "svgcairo" : "";
  if (device.empty()) throw InputError("plots are .png or .svg files, not '" + file.string() + "'");
  // plgDevs fills caller-owned arrays; n is their size on input, the device count on output.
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

void draw_view(plstream& pls, const View& view, const std::vector<Polygon3>& wetted, const std::vector<Polygon3>& lid,
               const Vec3& lo, const Vec3& hi, PLFLT x0, PLFLT x1, PLFLT y0, PLFLT y1) {
  const Real pad_u = 0.04 * (hi[view.u] - lo[view.u]) + 1e-9, pad_v = 0.04 * (hi[view.v] - lo[view.v]) + 1e-9;
  const PLFLT umin = lo[view.u] - pad_u, umax = hi[view.u] + pad_u;
  const PLFLT vmin = lo[view.v] - pad_v, vmax = hi[view.v] + pad_v;
  pls.col0(1);
  pls.vpas(x0, x1, y0, y1, (vmax - vmin) / (umax - umin));  // equal scale on both axes
  pls.wind(umin, umax, vmin, vmax);
  pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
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
  draw(lid, 8);
}

}  // namespace

void plot_mesh_views(const std::vector<Polygon3>& wetted, const std::vector<Polygon3>& lid, const std::string& title,
                     const fs::path& file) {
  if (wetted.empty()) throw InputError("no panels to plot");
  const std::string device = cairo_device_for(file);
  Vec3 lo = wetted[0][0], hi = lo;
  for (const auto* polys : {&wetted, &lid})
    for (const Polygon3& poly : *polys)
      for (const Vec3& p : poly) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  plsexit(plot_exit_handler);
  {
    auto pls = std::make_unique<plstream>();
    pls->sdev(device.c_str());
    pls->sfnam(file.c_str());
    pls->spage(0, 0, 1600, 1200, 0, 0);
    pls->scolbg(255, 255, 255);
    pls->scol0(1, 0, 0, 0);          // axes and text: black
    pls->scol0(9, 31, 90, 166);      // wetted panels: blue
    pls->scol0(8, 230, 120, 20);     // lid panels: orange
    pls->init();
    pls->adv(0);
    pls->schr(0, 0.75);
    pls->width(1.0);
    draw_view(*pls, {0, 1, "Plan view (from above)", "x (m)", "y (m)"}, wetted, lid, lo, hi, 0.07, 0.97, 0.54, 0.88);
    draw_view(*pls, {0, 2, "Profile (from port)", "x (m)", "z (m)"}, wetted, lid, lo, hi, 0.09, 0.62, 0.12, 0.44);
    draw_view(*pls, {1, 2, "Body plan (from ahead)", "y (m)", "z (m)"}, wetted, lid, lo, hi, 0.72, 0.97, 0.12, 0.44);
    // Title and legend, in page coordinates.
    pls->vpor(0.0, 1.0, 0.0, 1.0);
    pls->wind(0.0, 1.0, 0.0, 1.0);
    pls->col0(1);
    pls->schr(0, 1.1);
    pls->ptex(0.5, 0.955, 1.0, 0.0, 0.5, title.c_str());
    pls->schr(0, 0.75);
    auto legend_entry = [&](PLFLT x, int colour, const char* text) {
      const PLFLT lx[2] = {x, x + 0.04}, ly[2] = {0.035, 0.035};
      pls->col0(colour);
      pls->width(2.0);
      pls->line(2, lx, ly);
      pls->width(1.0);
      pls->col0(1);
      pls->ptex(x + 0.05, 0.035, 1.0, 0.0, 0.0, text);
    };
    legend_entry(0.30, 9, "wetted panels");
    if (!lid.empty()) legend_entry(0.55, 8, "lid (interior free-surface) panels");
  }
  plsexit(nullptr);
}

}  // namespace seaload
