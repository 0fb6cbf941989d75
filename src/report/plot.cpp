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
  const char** menu = nullptr;
  const char** names = nullptr;
  int n = 0;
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
    pls->schr(0, 1.1);
    pls->width(1.0);
    draw_view(*pls, {0, 1, "Plan view (from above)", "x (m)", "y (m)"}, wetted, lid, lo, hi, 0.08, 0.95, 0.55, 0.90);
    draw_view(*pls, {0, 2, "Profile (from port)", "x (m)", "z (m)"}, wetted, lid, lo, hi, 0.08, 0.60, 0.10, 0.45);
    draw_view(*pls, {1, 2, "Body plan (from ahead)", "y (m)", "z (m)"}, wetted, lid, lo, hi, 0.68, 0.97, 0.10, 0.45);
    // Title and legend.
    pls->vpor(0.0, 1.0, 0.0, 1.0);
    pls->wind(0.0, 1.0, 0.0, 1.0);
    pls->col0(1);
    pls->schr(0, 1.5);
    pls->ptex(0.5, 0.965, 1.0, 0.0, 0.5, title.c_str());
    pls->schr(0, 1.0);
    pls->col0(9);
    pls->ptex(0.60, 0.03, 1.0, 0.0, 1.0, "#(229) wetted panels");
    if (!lid.empty()) {
      pls->col0(8);
      pls->ptex(0.64, 0.03, 1.0, 0.0, 0.0, "#(229) lid panels");
    }
  }
  plsexit(nullptr);
}

}  // namespace seaload
