// Wave scatter diagrams: occurrences of sea states by class of Hs and wave period.
//
// CSV format (scatter/README.md): '#' comment lines, of which "# source: TEXT" and
// "# duration_hours: D" (default 3) are read; a header "Hs_m\Tz_s,T1,T2,..." (or Tp_s, T1_s)
// giving the period class mid-points; then one row per Hs class "Hs,count,count,...", counts >= 0.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "seaload/environment/spectrum.hpp"

namespace seaload {

struct ScatterDiagram {
  std::vector<Real> hs;      // class mid-points, m
  std::vector<Real> period;  // class mid-points, s
  PeriodKind period_kind = PeriodKind::zero_crossing;
  Eigen::MatrixXd counts;    // counts(i, j): Hs class i, period class j
  std::string source;
  Real duration_hours = 3;   // sea-state duration the table stands for
  std::string file;

  Real total() const { return counts.sum(); }
  Real probability(int i, int j) const { return counts(i, j) / total(); }
  std::vector<Real> hs_marginal() const;      // probabilities per Hs class
  std::vector<Real> period_marginal() const;  // probabilities per period class
  Real mean_period() const;                   // sum p T
  Real cycle_mean_period() const;             // 1 / sum (p / T): the mean period of all wave cycles
  // Class edges, midway between mid-points (the outer ones half a class beyond).
  std::vector<Real> hs_edges() const;
  std::vector<Real> period_edges() const;
};

ScatterDiagram read_scatter_diagram(const std::filesystem::path& file);

const char* period_name(PeriodKind kind);  // "Tz", "Tp", "T1"

}  // namespace seaload
