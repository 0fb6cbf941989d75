// seaload spectrum | contour | fit
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/parse.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/environment/contour.hpp"
#include "seaload/environment/spectrum.hpp"
#include "seaload/study/results_json.hpp"

namespace seaload::cli {

namespace {

void add_spectrum(CLI::App& app) {
  struct Options {
    std::string type, omega = "0.05:3.0:120", csv, normalisation = "exact", ochi;
    double hs = 0, tp = 0, tz = 0, t1 = 0, gamma = 3.3;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("spectrum", "A wave spectrum S(omega), its moments and periods");
  cmd->add_option("TYPE", o->type,
                  "issc | pierson-moskowitz | jonswap | torsethaugen | ochi-hubble, or a CSV file of a tabulated spectrum")
      ->required();
  cmd->add_option("--hs", o->hs, "Significant wave height, m");
  auto* tp = cmd->add_option("--tp", o->tp, "Peak period, s");
  auto* tz = cmd->add_option("--tz", o->tz, "Zero-crossing period, s")->excludes(tp);
  cmd->add_option("--t1", o->t1, "Mean period, s")->excludes(tp)->excludes(tz);
  cmd->add_option("--gamma", o->gamma, "JONSWAP peak enhancement (0: DNV-RP-C205 default from Tp/sqrt(Hs))")->capture_default_str();
  cmd->add_option("--normalisation", o->normalisation, "JONSWAP: exact (m0 = Hs^2/16) or dnv (1 - 0.287 ln gamma)")
      ->check(CLI::IsMember(enum_names<JonswapNormalisation>()))
      ->capture_default_str();
  cmd->add_option("--ochi-hubble", o->ochi, "Ochi-Hubble: HS1,WM1,LAMBDA1,HS2,WM2,LAMBDA2 (m, rad/s)");
  cmd->add_option("--omega", o->omega, "Frequencies FROM:TO:N (rad/s) for the table")->capture_default_str();
  cmd->add_option("--csv", o->csv, "Write omega,S to this CSV file");
  cmd->add_flag("--json", o->json, "JSON on stdout");
  cmd->callback([o] {
    SpectrumPtr s;
    if (o->type == "ochi-hubble") {
      const std::vector<Real> v = parse_list(o->ochi, "--ochi-hubble");
      if (v.size() != 6) throw InputError("--ochi-hubble needs six numbers HS1,WM1,LAMBDA1,HS2,WM2,LAMBDA2");
      s = ochi_hubble_spectrum({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    } else if (lowercase_extension(o->type) == "csv") {
      s = read_tabulated_spectrum(o->type);
    } else {
      SpectrumRequest r;
      const std::vector<std::string> names = enum_names<SpectrumType>();
      if (std::find(names.begin(), names.end(), o->type) == names.end())
        throw InputError("unknown spectrum '" + o->type + "': expected " + list_of_names(names) + ", ochi-hubble or a .csv file");
      r.type = enum_from_string<SpectrumType>(o->type, "TYPE");
      if (!(o->hs > 0)) throw InputError("--hs must be a positive height in metres, found " + std::to_string(o->hs));
      r.hs = o->hs;
      r.period = o->tp > 0 ? o->tp : o->tz > 0 ? o->tz : o->t1;
      r.period_kind = o->tp > 0 ? PeriodKind::peak : o->tz > 0 ? PeriodKind::zero_crossing : PeriodKind::mean;
      if (!(r.period > 0)) throw InputError("give the period as --tp, --tz or --t1 (a positive number of seconds)");
      r.gamma = o->gamma;
      r.normalisation = enum_from_string<JonswapNormalisation>(o->normalisation, "--normalisation");
      s = make_spectrum(r);
    }
    const SpectralMoments m = spectral_moments(*s);
    const std::vector<Real> omega = parse_range(o->omega, "--omega");
    if (!o->csv.empty())
      write_file_atomically(o->csv, [&](std::ostream& out) {
        out << "# " << s->description() << "\nomega_rad_s,S_m2s_rad\n" << std::setprecision(10);
        for (Real w : omega) out << w << "," << s->density(w) << "\n";
      });
    nlohmann::json j = {{"spectrum", s->description()}, {"m0", m.m0}, {"m1", m.m1}, {"m2", m.m2}, {"hs", m.hs},
                        {"tp", m.tp}, {"t1", m.t1}, {"tz", m.tz}};
    if (o->json) {
      nlohmann::json table = nlohmann::json::array();
      for (Real w : omega) table.push_back({w, s->density(w)});
      j["omega_s"] = table;
      std::cout << j.dump(2) << "\n";
    } else {
      print_table(std::cout, s->description(), j);
    }
  });
}

void add_contour(CLI::App& app) {
  struct Options {
    std::string model, method = "iform", csv;
    double years = 0, hours = 3;
    int points = 360;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("contour", "Environmental contour of a joint Hs-T model");
  cmd->add_option("--model", o->model, "dnv-north-atlantic | dnv-world-wide | vbg2012 | MODEL.toml")->required();
  cmd->add_option("--return-period-years", o->years, "Return period, years")->required();
  cmd->add_option("--duration-hours", o->hours, "Sea-state duration, hours")->capture_default_str();
  cmd->add_option("--method", o->method, "iform | isorm | hdc")->check(CLI::IsMember(enum_names<ContourMethod>()))->capture_default_str();
  cmd->add_option("--points", o->points, "Points on the contour")->check(CLI::Range(8, 100000))->capture_default_str();
  cmd->add_option("--csv", o->csv, "Write the contour as hs_m,t_s to this CSV file");
  cmd->add_flag("--json", o->json, "JSON on stdout");
  cmd->callback([o] {
    if (!(o->years > 0)) throw InputError("--return-period-years must be positive");
    if (!(o->hours > 0)) throw InputError("--duration-hours must be positive");
    const JointModel m = lowercase_extension(o->model) == "toml" ? read_joint_model(o->model) : predefined_joint_model(o->model);
    const EnvironmentalContour c = environmental_contour(m, o->years, o->hours, contour_method_from_string(o->method), o->points);
    const std::string T = period_name(m.period_kind);
    if (!o->csv.empty())
      write_file_atomically(o->csv, [&](std::ostream& out) {
        out << "# " << o->method << " contour of " << m.name << ", " << o->years << "-year return period, " << o->hours
            << "-hour sea states\nhs_m," << (T == "Tz" ? "tz_s" : T == "Tp" ? "tp_s" : "t1_s") << "\n" << std::setprecision(8);
        for (const auto& [h, t] : c.points) out << h << "," << t << "\n";
      });
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& [h, t] : c.points) pts.push_back({h, t});
    nlohmann::json j = {{"model", m.name},       {"method", o->method},         {"period", T},
                        {"max_hs", c.max_hs},    {"t_at_max_hs", c.t_at_max_hs}, {"max_t", c.max_t},
                        {"hs_at_max_t", c.hs_at_max_t}, {"exceedance_probability", c.exceedance_probability}};
    if (c.method != ContourMethod::highest_density) j["beta"] = c.beta;
    else j["density_level"] = c.density_level;
    if (o->json) {
      j["points"] = pts;
      std::cout << j.dump(2) << "\n";
    } else {
      print_table(std::cout, o->method + " contour", j);
    }
  });
}

void add_fit(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("fit", "Fit a joint Hs-T model to a scatter diagram or a sea-state series");
  cmd->add_option("DATA", *file, "Scatter diagram CSV (header Hs_m\\Tz_s,...) or series CSV (header hs_m,tz_s)")->required();
  cmd->add_option("-o,--output", *out, "Model file to write (TOML; default: printed on stdout)");
  cmd->callback([=] {
    std::ifstream in(*file);
    if (!in) throw InputError("cannot open '" + *file + "'");
    std::string line;
    while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
    }
    JointModelFit fit;
    if (line.rfind("Hs_m\\", 0) == 0) {
      fit = fit_joint_model(read_scatter_diagram(*file));
    } else {
      std::vector<Real> hs, t;
      PeriodKind kind;
      read_sea_state_series(*file, hs, t, kind);
      fit = fit_joint_model(hs, t, kind);
    }
    const std::string comment = "seaload joint model, " + fit.summary();
    log_info(fit.summary());
    if (out->empty()) {
      write_joint_model(fit.model, std::cout, comment);
      return;
    }
    write_file_atomically(*out, [&](std::ostream& os) { write_joint_model(fit.model, os, comment); });
    std::cout << "model: " << *out << "\n";
  });
}

}  // namespace

void add_environment_commands(CLI::App& app) {
  add_spectrum(app);
  add_contour(app);
  add_fit(app);
}

}  // namespace seaload::cli
