#include "seaload/design/short_term.hpp"

#include <algorithm>
#include <cstdio>

#include "seaload/core/errors.hpp"

namespace seaload {

Real statistic_of(const ShortTermDesignRow& row, DesignStatistic statistic) {
  const ShortTermStatistics& s = row.statistics;
  switch (statistic) {
    case DesignStatistic::rms: return s.rms;
    case DesignStatistic::significant: return s.significant_amplitude;
    case DesignStatistic::mpm: return s.most_probable_maximum;
    case DesignStatistic::extreme: return row.fractile_extreme;
  }
  return 0;
}

std::string statistic_name(DesignStatistic statistic, Real fractile) {
  switch (statistic) {
    case DesignStatistic::rms: return "RMS";
    case DesignStatistic::significant: return "significant amplitude";
    case DesignStatistic::mpm: return "most probable maximum";
    case DesignStatistic::extreme: {
      char p[32];
      std::snprintf(p, sizeof p, "%.3g", fractile);
      return std::string(p) + "-fractile extreme";
    }
  }
  return "";
}

std::vector<ShortTermDesignRow> short_term_design_rows(const std::vector<TransferFunction>& tfs, const WaveSpectrum& sea,
                                                       const std::string& name, const ShortTermDesignOptions& o) {
  if (!(o.duration_hours > 0)) throw InputError("the sea-state duration must be positive");
  if (!(o.fractile > 0 && o.fractile < 1)) throw InputError("the fractile must be between 0 and 1");
  std::vector<ShortTermDesignRow> rows;
  for (const TransferFunction& tf : tfs) {
    std::vector<std::pair<ResponseMoments, ShortTermDesignRow>> found;
    Real largest_m0 = 0;
    for (size_t v = 0; v < tf.speed_kn().size(); ++v)
      for (Real heading : tf.heading_deg()) {
        const ResponseMoments m = response_moments(tf, sea, heading, v, o.spreading, o.gravity);
        largest_m0 = std::max(largest_m0, m.m0);
        found.push_back({m, {tf.name(), name, heading, tf.speed_kn()[v], {}, 0}});
      }
    // A response that vanishes by symmetry (roll in head seas) is round-off there, not a response:
    // below 1e-18 of its largest m0 (1e-9 of its largest RMS) it is left out.
    for (auto& [m, row] : found) {
      if (!(m.m0 > 1e-18 * largest_m0) || !(m.m2 > 0)) continue;
      row.statistics = short_term_statistics(m, o.duration_hours * 3600);
      row.fractile_extreme = maximum_fractile(m.m0, row.statistics.cycles, o.fractile);
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace seaload
