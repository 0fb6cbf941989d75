// seaload longterm --rao RAO.csv --scatter FILE [...]
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/stats/long_term.hpp"
#include "seaload/study/results_json.hpp"

namespace seaload::cli {

void add_longterm_command(CLI::App& app) {
  struct Options {
    std::string rao, scatter, spectrum = "issc", headings = "uniform", speeds;
    double gamma = 3.3, probability = 0, years = 0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("longterm", "Long-term design value of a response over a scatter diagram");
  cmd->add_option("--rao", o->rao, "RAO CSV: omega,heading_deg,speed_kn,amplitude,phase_deg")->required();
  cmd->add_option("--scatter", o->scatter, "Scatter diagram CSV")->required();
  cmd->add_option("--spectrum", o->spectrum, "issc | jonswap")->check(CLI::IsMember(enum_names<SpectrumFamily>()))->capture_default_str();
  cmd->add_option("--gamma", o->gamma, "JONSWAP peak enhancement (0: DNV default)")->capture_default_str();
  cmd->add_option("--headings", o->headings, "uniform (equally likely: 30 deg apart, or the RAO's own headings when they do not span the circle) or a CSV heading_deg,probability")->capture_default_str();
  cmd->add_option("--speeds", o->speeds, "CSV speed_kn,probability (default: the RAO's speeds, equally likely)");
  auto* p = cmd->add_option("--probability", o->probability, "Exceedance probability per cycle (default 1e-8)");
  cmd->add_option("--return-period-years", o->years, "Return period, years")->excludes(p);
  cmd->add_flag("--json", o->json, "JSON on stdout");
  cmd->callback([o] {
    const TransferFunction tf = read_transfer_function(o->rao);
    const ScatterDiagram sd = read_scatter_diagram(o->scatter);
    LongTermSetup setup;
    setup.spectrum = spectrum_family_from_string(o->spectrum);
    setup.jonswap_gamma = o->gamma;
    setup.headings = o->headings == "uniform" ? uniform_headings(tf) : read_weighted_values(o->headings, "heading_deg,probability");
    setup.speeds = o->speeds.empty() ? equally_likely(tf.speed_kn()) : read_weighted_values(o->speeds, "speed_kn,probability");
    if (o->probability < 0 || o->probability >= 1) throw InputError("--probability must be between 0 and 1");
    DesignLevel level;
    if (o->years != 0) level.return_period_years = o->years;
    else level.probability = o->probability > 0 ? o->probability : 1e-8;
    const DesignValue design = design_value(long_term_cases(tf, sd, setup), sd.duration_hours, level);
    const LongTermStatistics& lt = design.statistics;
    const Real q = design.probability, x = design.value;
    const auto w = lt.weibull_fit();
    auto shares = [](const std::vector<Contribution>& c) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : c) a.push_back({{"what", e.what}, {"fraction", e.fraction}});
      return a;
    };
    nlohmann::json j = {{"response", tf.name()},
                        {"design_value", x},
                        {"probability", q},
                        {"cycles", 1 / q},
                        {"mean_upcrossing_rate", lt.mean_upcrossing_rate()},
                        {"dominant_sea_states", shares(lt.dominant_sea_states(x))},
                        {"by_heading", shares(lt.by_heading(x))},
                        {"by_speed", shares(lt.by_speed(x))},
                        {"weibull", {{"shape", w.shape}, {"scale", w.scale}}}};
    if (o->years != 0) {
      j["return_period_years"] = o->years;
      j["sea_state_grouped_value"] = lt.sea_state_grouped_value(o->years);
    }
    if (o->json) std::cout << j.dump(2) << "\n";
    else print_table(std::cout, "long-term " + tf.name(), j);
  });
}

}  // namespace seaload::cli
