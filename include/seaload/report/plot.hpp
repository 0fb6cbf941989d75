// Plots for reports, drawn with PLplot's cairo drivers (PNG or SVG by the file's extension).
// Titles, axis labels and legend entries are label markup (page.hpp): "m/s^2", Unicode allowed.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

using Polygon3 = std::vector<Vec3>;

// Three orthographic views of a panel mesh (plan from above, profile from port, body plan from
// ahead) at equal scale, wetted panels in blue and lid panels in orange, axes in metres.
void plot_mesh_views(const std::vector<Polygon3>& wetted_panels, const std::vector<Polygon3>& lid_panels,
                     const std::string& title, const std::filesystem::path& file);

// Line plots: one curve per entry with a legend, labelled axes (units in the labels).
// colour: an index into the palette of 7 (-1: by the curve's position); line_style: PLplot's
// 1 (solid) to 8 (dashed and dotted patterns); marker > 0: the points alone, as PLplot's symbol
// of that code (plpoin: 2 a cross, 4 a circle, 17 a dot ...), scaled by marker_size.
struct Curve {
  std::string label;
  std::vector<Real> x, y;
  int colour = -1, line_style = 1;
  int marker = 0;
  Real marker_size = 1;
};
struct PlotLabels {
  std::string title, x_label, y_label;
  Real y_headroom = 1.05;  // the y axis's top over the largest value (room for the legend above the data)
};
void plot_curves(const std::vector<Curve>& curves, const PlotLabels& labels, const std::filesystem::path& file);

// A transfer function: its amplitude above (y_label) and its phase in degrees below (-180 to
// 180), one curve per entry, against one or more x axes side by side (e.g. frequency and
// wavelength); the legend in the right margin: `legend` (a curve's label, colour and style,
// x and y unused; colour -1 is black), or when empty the last column's amplitude curves.
struct TransferFunctionAxis {
  std::string x_label;
  std::vector<Curve> amplitude, phase_deg;
};
void plot_amplitude_and_phase(const std::vector<TransferFunctionAxis>& columns, const std::string& title, const std::string& y_label,
                              const std::filesystem::path& file, const std::vector<Curve>& legend = {});

// Line plots in a grid of frames, `columns` across and as many rows as needed, each frame its
// own labels (title, axes with units) and curves, one legend for all in the right margin (as
// plot_amplitude_and_phase's) and the title above.
struct CurvePanel {
  PlotLabels labels;
  std::vector<Curve> curves;
};
void plot_curve_panels(const std::vector<CurvePanel>& panels, int columns, const std::string& title, const std::vector<Curve>& legend,
                       const std::filesystem::path& file);

// A polar plot over heading: each curve's x the heading (deg, 0 following seas, 180 head seas at
// the top, 90 from starboard on the right), y the radius, mirrored to the other side when
// `mirror` (a hull symmetric about its centreplane); rings labelled in `radius_label`.
void plot_polar(const std::vector<Curve>& curves, const std::string& title, const std::string& radius_label, bool mirror,
                const std::filesystem::path& file);

// A polar chart over heading and speed (an operability chart): heading on the angle as in
// plot_polar (head seas at the top), speed on the radius, each (speed, heading) cell a wedge
// filled by value[s][h] on a colour scale from value_min to value_max, the number cell_mark[s][h]
// printed in it (0: none) and explained by `mark_notes` (entry k for mark k + 1) beside the chart;
// mirrored to the other side when `mirror`.
struct PolarChart {
  std::vector<Real> heading_deg, speed_kn;  // increasing
  std::vector<std::vector<Real>> value;
  std::vector<std::vector<int>> cell_mark;
  std::vector<std::string> mark_notes;
  Real value_min = 0, value_max = 1;
  std::string value_label, title;
  bool mirror = false;
  bool high_is_good = true;  // the scale runs red (low) to green (high); false: the other way
};
void plot_polar_chart(const PolarChart& chart, const std::filesystem::path& file);

// A map of a quantity over the period-Hs plane (a response over the sea states): value[i][j] at
// (period[j], hs[i]) on a regular grid, shaded cell by cell with labelled contour lines and a
// colour scale, the scatter diagram's counts (classes by their edges, empty when none) printed in
// their cells and curves (environmental contours) drawn over it.
struct MapPlot {
  std::vector<Real> period, hs;
  std::vector<std::vector<Real>> value;
  std::string value_label;  // the colour scale's, with its unit
  std::vector<Real> scatter_hs_edges, scatter_period_edges;
  std::vector<std::vector<Real>> scatter_counts;
  std::vector<Curve> overlays;
  PlotLabels labels;
};
void plot_map(const MapPlot& plot, const std::filesystem::path& file);

// A wave scatter diagram: cells shaded by occurrence with their counts printed, and curves (such
// as environmental contours) drawn over it. counts[i][j]: Hs class i, period class j.
struct ScatterPlot {
  std::vector<Real> hs_edges, period_edges;
  std::vector<std::vector<Real>> counts;
  std::vector<Curve> overlays;  // x = period (s), y = Hs (m)
  PlotLabels labels;
  bool legend_beside = false;   // the legend right of the diagram (many entries), not over it
};
void plot_scatter_diagram(const ScatterPlot& plot, const std::filesystem::path& file);

}  // namespace seaload
