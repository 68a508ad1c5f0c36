// csd stability: contact duration, restitution and time-step limits.
#include "stability.h"

#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace csdcli {

namespace {

const std::map<std::string, silo::ContactModel> kModels = {{"hooke", silo::ContactModel::Hooke},
                                                           {"hertz", silo::ContactModel::Hertz}};
const std::map<std::string, silo::Partner> kPartners = {{"grain", silo::Partner::Grain},
                                                        {"frozen", silo::Partner::FrozenGrain},
                                                        {"wall", silo::Partner::Wall}};

} // namespace

CLI::App *add_stability(CLI::App &app, StabilityOptions &opt) {
  auto *c = app.add_subcommand(
      "stability", "Contact duration, restitution and time-step limits of LAMMPS gran/hooke and "
                   "gran/hertz/history contacts, without running LAMMPS (input's units). Exit "
                   "status 3 when --dt exceeds the hard limit");
  silo::ContactInput &st = opt.contact;
  c->add_option("--model", opt.model, "hooke or hertz")
      ->capture_default_str()
      ->check(CLI::IsMember(kModels));
  c->add_option("--kn", st.kn, "normal stiffness kn")->required()->check(kPositive);
  c->add_option("--gamma-n", st.gamma_n, "normal damping gamma_n (1/time)")
      ->required()
      ->check(kNonNegative);
  c->add_option("--dt", opt.dt, "time step to check")->check(kPositive);
  c->add_option("--v", st.v, "normal impact speed (Hertz; sqrt(g d) in reduced units)")
      ->capture_default_str()
      ->check(kPositive);
  c->add_option("--mass", st.mass, "grain mass (pi/6)")->capture_default_str()->check(kPositive);
  c->add_option("--radius", st.radius, "grain radius (1/2)")
      ->capture_default_str()
      ->check(kPositive);
  c->add_option("--partner", opt.partner, "grain, frozen (frozen grain) or wall")
      ->capture_default_str()
      ->check(CLI::IsMember(kPartners));
  c->add_option("--warn-divisor", st.warn_divisor, "dt_max = t_c / this")
      ->capture_default_str()
      ->check(kPositive);
  c->add_option("--fail-divisor", st.fail_divisor, "hard limit = t_c / this")
      ->capture_default_str()
      ->check(kPositive);
  add_format_flags(c, opt.format, {{Format::json, "JSON output (contact_time, dt_max, ...)"}});
  return c;
}

int cmd_stability(const StabilityOptions &opt) {
  silo::ContactInput in = opt.contact;
  in.model = kModels.at(opt.model);
  in.partner = kPartners.at(opt.partner);
  const silo::ContactResult r = silo::contact(in);
  const auto &dt = opt.dt;
  const std::string verdict = dt ? silo::classify_dt(r, *dt) : "";
  if (opt.format == Format::json) {
    nlohmann::json j = {{"model", opt.model},
                        {"partner", opt.partner},
                        {"meff", r.meff},
                        {"reff", r.reff},
                        {"contact_time", r.contact_time},
                        {"contact_time_undamped", r.contact_time_undamped},
                        {"restitution", r.restitution},
                        {"delta_max", r.delta_max},
                        {"dt_max", r.dt_max},
                        {"dt_damping", r.dt_damping},
                        {"dt_hard", r.dt_hard},
                        {"warn_divisor", in.warn_divisor},
                        {"fail_divisor", in.fail_divisor}};
    if (in.model == silo::ContactModel::Hooke) j["omega0"] = r.omega0;
    if (dt) {
      j["dt"] = *dt;
      j["steps_per_contact"] = r.contact_time / *dt;
      j["verdict"] = verdict;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print(std::cout, "{} contact, partner {}: meff = {:.5g}, R_eff = {:.5g}\n", opt.model,
               opt.partner, r.meff, r.reff);
    fmt::print(std::cout,
               "  contact time {:.5g} (undamped {:.5g}), restitution e = {:.4g}, max overlap "
               "{:.3g}\n",
               r.contact_time, r.contact_time_undamped, r.restitution, r.delta_max);
    fmt::print(std::cout,
               "  dt_max = t_c/{:g} = {:.4g} (recommended), hard limit t_c/{:g} = {:.4g}\n",
               in.warn_divisor, r.dt_max, in.fail_divisor, r.dt_hard);
    fmt::print(std::cout, "  damping limit 2/(gamma_n sqrt(R_eff delta_max)) = {:.4g}\n",
               r.dt_damping);
    if (dt)
      fmt::print(std::cout, "  dt = {:g}: {:.3g} steps per contact -> {}\n", *dt,
                 r.contact_time / *dt, verdict);
  }
  return dt && verdict == "fail" ? 3 : 0;
}

} // namespace csdcli
