// Mode shapes of generalised modes from CSV files.
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/parse.hpp"

namespace seaload {

std::vector<GeneralizedMode> read_mode_shapes_csv(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the mode-shape file", {source});
  std::string line;
  int number = 0;
  std::vector<GeneralizedMode> modes;
  auto cells = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) {
      c.erase(0, c.find_first_not_of(" \t\r"));
      c.erase(c.find_last_not_of(" \t\r") + 1);
      out.push_back(c);
    }
    return out;
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> c = cells(line);
    if (modes.empty()) {
      // Header.
      if (c.size() < 6 || (c.size() - 3) % 3 != 0 || c[0] != "x" || c[1] != "y" || c[2] != "z")
        throw InputError("expected the header x,y,z,NAME_ux,NAME_uy,NAME_uz,..., found '" + line + "'", {source, number});
      for (size_t k = 3; k < c.size(); k += 3) {
        const std::string name = c[k].size() > 3 ? c[k].substr(0, c[k].size() - 3) : "";
        if (name.empty() || c[k] != name + "_ux" || c[k + 1] != name + "_uy" || c[k + 2] != name + "_uz")
          throw InputError("expected columns NAME_ux,NAME_uy,NAME_uz, found '" + c[k] + "," + c[k + 1] + "," + c[k + 2] + "'", {source, number});
        modes.push_back({name, {}, {}});
      }
      continue;
    }
    if (c.size() != 3 + 3 * modes.size())
      throw InputError("expected " + std::to_string(3 + 3 * modes.size()) + " numbers, found " + std::to_string(c.size()), {source, number});
    std::vector<Real> v;
    for (const std::string& x : c) {
      try {
        v.push_back(parse_real(x, "mode-shape value"));
      } catch (const InputError& e) {
        throw InputError(e.what(), {source, number});
      }
    }
    for (size_t k = 0; k < modes.size(); ++k) {
      modes[k].points.emplace_back(v[0], v[1], v[2]);
      modes[k].displacement.emplace_back(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
    }
  }
  if (modes.empty() || modes[0].points.empty()) throw InputError("no mode shapes found (a header and one row per panel centroid)", {source});
  return modes;
}

std::vector<Vec3> displacement_at_panels(const GeneralizedMode& mode, const std::vector<Vec3>& centroids) {
  if (mode.field) return mode.field(centroids);
  if (mode.points.size() != mode.displacement.size())
    throw InputError("generalised mode '" + mode.name + "': " + std::to_string(mode.points.size()) + " points but " +
                     std::to_string(mode.displacement.size()) + " displacements");
  Real size = 0;
  for (const Vec3& c : centroids) size = std::max(size, c.norm());
  const Real tol = 1e-6 * std::max(size, 1.0);
  std::vector<Vec3> out;
  for (const Vec3& c : centroids) {
    size_t best = 0;
    Real dist = std::numeric_limits<Real>::infinity();
    for (size_t p = 0; p < mode.points.size(); ++p) {
      const Real d = (mode.points[p] - c).squaredNorm();
      if (d < dist) dist = d, best = p;
    }
    if (!(std::sqrt(dist) <= tol)) {
      std::ostringstream s;
      s << "generalised mode '" << mode.name << "' has no displacement at the panel centroid (" << c.x() << ", " << c.y() << ", "
        << c.z() << ")";
      throw InputError(s.str());
    }
    out.push_back(mode.displacement[best]);
  }
  return out;
}

std::vector<Mat3> displacement_gradient_at_panels(const GeneralizedMode& mode, const std::vector<Vec3>& centroids) {
  if (!mode.field || centroids.empty()) return {};
  Vec3 lo = centroids.front(), hi = lo;
  for (const Vec3& c : centroids) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  const Real step = 1e-5 * std::max((hi - lo).maxCoeff(), 1e-12);
  std::vector<Vec3> probes;
  probes.reserve(6 * centroids.size());
  for (const Vec3& c : centroids)
    for (int b = 0; b < 3; ++b)
      for (const Real sign : {1.0, -1.0}) probes.push_back(c + sign * step * Vec3::Unit(b));
  const std::vector<Vec3> u = mode.field(probes);
  std::vector<Mat3> out(centroids.size());
  for (size_t i = 0; i < centroids.size(); ++i)
    for (int b = 0; b < 3; ++b) out[i].col(b) = (u[6 * i + 2 * b] - u[6 * i + 2 * b + 1]) / (2 * step);
  return out;
}

}  // namespace seaload
