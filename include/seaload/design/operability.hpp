// Operability: criteria on responses (RMS, significant amplitude, the probability per response
// cycle of exceeding a level, Ochi's slamming probability), the limiting significant wave height
// of a wave period at one heading and speed, and the share of a scatter diagram's sea states
// within it; the NORDFORSK (1987) limits read from the shipped table (criteria/).
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
#include "seaload/environment/scatter.hpp"
#include "seaload/stats/transfer_function.hpp"

namespace seaload {

enum class CriterionStatistic { rms, significant, exceedance_probability, slamming_probability, motion_sickness_incidence };
template <>
struct EnumNames<CriterionStatistic> {
  static const std::vector<std::pair<CriterionStatistic, const char*>>& list() {
    static const std::vector<std::pair<CriterionStatistic, const char*>> v = {{CriterionStatistic::rms, "rms"},
                                                                                {CriterionStatistic::significant, "significant"},
                                                                                {CriterionStatistic::exceedance_probability, "exceedance_probability"},
                                                                                {CriterionStatistic::slamming_probability, "slamming_probability"},
                                                                                {CriterionStatistic::motion_sickness_incidence, "motion_sickness_incidence"}};
    return v;
  }
};

// Whether a statistic is a probability per response cycle (its limit in (0, 1), its level a
// threshold): exceedance_probability and slamming_probability.
inline bool is_probability(CriterionStatistic s) {
  return s == CriterionStatistic::exceedance_probability || s == CriterionStatistic::slamming_probability;
}

struct OperabilityCriterion {
  std::string name;      // as tables and charts show it
  std::string response;  // the transfer function it limits
  CriterionStatistic statistic = CriterionStatistic::rms;
  // rms, significant: in the response's unit; probabilities: per response cycle, in (0, 1);
  // motion_sickness_incidence: percent of people sick in 2 hours, in (0, 100), of a vertical
  // acceleration (m/s^2).
  Real limit = 0;
  // exceedance_probability: the level (deck wetness: the freeboard); slamming_probability: the
  // clearance the relative motion must exceed (keel emergence: the draft there; a SWATH's wet deck:
  // its height above the mean free surface), m.
  Real threshold = 0;
  // slamming_probability: the relative velocity an impact needs, m/s (Ochi 1964: 0.093 sqrt(g L)).
  Real threshold_velocity = 0;
  std::string source;  // where the limit comes from
};

// Ochi's (1964) threshold velocity for slamming, 12 ft/s at a length of 520 ft scaled by Froude:
// 0.093 sqrt(g L).
Real ochi_threshold_velocity(Real length_m, Real gravity);

// The criterion's statistic of a response with moments m (in encounter frequency): sqrt(m0),
// 2 sqrt(m0), exp(-a^2 / 2 m0) (Rayleigh amplitudes), Ochi's joint probability of the relative
// motion exceeding the clearance c with its velocity above v_th, exp(-c^2 / 2 m0 - v_th^2 / 2 m2),
// or the motion sickness incidence of a vertical acceleration (motion_sickness_incidence).
Real criterion_value(const OperabilityCriterion& criterion, const ResponseMoments& m, Real gravity);

// O'Hanlon & McCauley (1974) as Lloyd (1989) gives it: the percentage of people sick after 2 hours
// of vertical motion of mean absolute acceleration a at frequency omega (rad/s),
// MSI = 100 Phi((log10(a / g) - mu) / 0.4), mu = -0.819 + 2.32 (log10 omega)^2; for an irregular
// motion a = 0.798 sqrt(m0) (the mean of |a| of a Gaussian process, sqrt(2/pi) sigma) and omega its
// mean zero-crossing frequency sqrt(m2/m0).
Real motion_sickness_incidence(Real mean_absolute_acceleration, Real omega, Real gravity);

// The largest Hs meeting the criterion when the moments at Hs = hs are m and scale as Hs^2 (the
// RAOs held fixed): the inverse of criterion_value; infinite when the response vanishes.
Real criterion_limiting_hs(const OperabilityCriterion& criterion, const ResponseMoments& m, Real hs, Real gravity);

struct LimitingWaveHeight {
  Real hs = 0;              // m, at most the cap
  int governing = -1;       // the criterion that sets it (its index); -1 when capped
  int evaluations = 0;      // sea states the moments were computed in
  bool capped = false;      // every criterion still met at the cap
};

// The limiting Hs at one wave period, heading and speed: `moments(hs)` gives each criterion's
// response moments in the sea state of that Hs. The fixed point hs = min over the criteria of
// criterion_limiting_hs at hs, iterated from the cap until it moves less than tolerance x hs: one
// step when the RAOs do not depend on the sea state, a few when the drag is linearized in it.
// NumericalError when it does not settle in max_iterations.
LimitingWaveHeight limiting_wave_height(const std::vector<OperabilityCriterion>& criteria,
                                        const std::function<std::vector<ResponseMoments>(Real hs)>& moments, Real cap_hs,
                                        Real gravity, Real tolerance = 1e-3, int max_iterations = 30);

// The share of the scatter diagram's occurrences within the limits, the limiting Hs given per
// period class: a cell counts by the share of its Hs class below the limit (uniform in the class).
Real operability_fraction(const ScatterDiagram& scatter, const std::vector<Real>& limiting_hs_by_period);
// The occurrences each period class loses (cells above its limiting Hs), as the fraction does.
std::vector<Real> lost_occurrence_by_period(const ScatterDiagram& scatter, const std::vector<Real>& limiting_hs_by_period);

// A table of criteria limits by category (criteria/nordforsk1987.csv): '#' comment lines, a header
// "table,category,COLUMN,..." and a row per category; a cell empty (no criterion), a number, or
// length-dependent "A (L<=L1 m) to B (L>=L2 m)" (linear in L between). Columns ending _rms_g are
// RMS accelerations in g, _rms_deg RMS angles in degrees, _probability probabilities per cycle.
struct CriteriaTable {
  std::string file;
  std::vector<std::string> columns;                          // after table and category
  std::map<std::string, std::vector<std::string>> category;  // its cells, by category
};
CriteriaTable read_criteria_table(const std::filesystem::path& file);
// The category's limit in a column for a vessel of length L, in SI (m/s^2, rad, probability);
// InputError naming the table for an unknown category or column, or an empty cell.
Real criteria_table_limit(const CriteriaTable& table, const std::string& category, const std::string& column, Real length_m, Real gravity);

}  // namespace seaload
