// Design-load tables, short-term part: for each response, sea state, heading and speed, the RMS,
// significant amplitude 2 sqrt(m0), zero-crossing period, most probable maximum sqrt(2 m0 ln N)
// and the p-fractile extreme in the sea state's duration (the level the largest of the N = D/Tz
// Rayleigh maxima stays below with probability p), N and the moments in encounter frequency.
#pragma once
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
#include "seaload/stats/short_term.hpp"

namespace seaload {

// The short-term statistic a search maximises or a polar plot shows (extreme: the p-fractile one).
enum class DesignStatistic { rms, significant, mpm, extreme };
template <>
struct EnumNames<DesignStatistic> {
  static const std::vector<std::pair<DesignStatistic, const char*>>& list() {
    static const std::vector<std::pair<DesignStatistic, const char*>> v = {
        {DesignStatistic::rms, "rms"}, {DesignStatistic::significant, "significant"}, {DesignStatistic::mpm, "mpm"}, {DesignStatistic::extreme, "extreme"}};
    return v;
  }
};

struct ShortTermDesignOptions {
  Real duration_hours = 3;  // of each sea state
  Real fractile = 0.9;      // p of the p-fractile extreme
  std::vector<SpreadingDirection> spreading{{0.0, 1.0}};
  Real gravity = default_gravity;
};

struct ShortTermDesignRow {
  std::string response, sea_state;
  Real heading_deg = 0, speed_kn = 0;
  ShortTermStatistics statistics;
  Real fractile_extreme = 0;
};

// That statistic of a row, and its name in words ("most probable maximum", "0.9-fractile extreme").
Real statistic_of(const ShortTermDesignRow& row, DesignStatistic statistic);
std::string statistic_name(DesignStatistic statistic, Real fractile);

// The rows of one sea state for the transfer functions in it (per heading and speed of each);
// a combination without response (m0 zero or round-off, below 1e-18 of the response's largest:
// roll in head seas) is left out. InputError for a
// duration or fractile out of range.

std::vector<ShortTermDesignRow> short_term_design_rows(const std::vector<TransferFunction>& transfer_functions, const WaveSpectrum& sea_state,
                                                       const std::string& sea_state_name, const ShortTermDesignOptions& options);

}  // namespace seaload
