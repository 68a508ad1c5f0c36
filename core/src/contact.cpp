#include "silo/contact.h"

#include "silo/errors.h"
#include "silo/gsl_guard.h"

#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_gamma.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

namespace silo {

namespace {

struct HertzParams {
  double kn, gamma_n, meff, reff;
};

// y = (delta, delta'); meff delta'' = -sqrt(reff delta) (kn delta + meff gamma_n delta').
int hertz_rhs(double, const double y[], double dydt[], void *p) {
  const auto &h = *static_cast<HertzParams *>(p);
  const double d = std::max(y[0], 0.0);
  dydt[0] = y[1];
  dydt[1] = -std::sqrt(h.reff * d) * (h.kn * d / h.meff + h.gamma_n * y[1]);
  return GSL_SUCCESS;
}

// Integrates one damped Hertz collision; returns (contact time, restitution).
void hertz_damped(const ContactInput &in, ContactResult &r) {
  const double beta = hertz_damping_number(in.gamma_n, r);
  if (beta > kMaxHertzDamping) {
    std::ostringstream o;
    o << std::setprecision(4) << "--gamma-n " << in.gamma_n
      << " overdamps the Hertz contact: gamma_n sqrt(R_eff delta_max) t_c = " << beta << " exceeds "
      << kMaxHertzDamping
      << ", where grains hardly rebound and the contact equation is too stiff to integrate; "
         "lower --gamma-n below "
      << in.gamma_n * kMaxHertzDamping / beta << ".";
    throw InputError(o.str());
  }
  HertzParams hp{in.kn, in.gamma_n, r.meff, r.reff};
  gsl_odeiv2_system sys{&hertz_rhs, nullptr, 2, &hp};
  const double h0 = r.contact_time_undamped * 1e-4;
  const GslStatusScope gsl;
  std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> drv(
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, h0, 1e-12, 1e-12),
      &gsl_odeiv2_driver_free);
  if (!drv) check_gsl(GSL_ENOMEM, "The Hertz collision integration", "out of memory.");
  // A bounded number of ODE steps per output step: the damping cap above keeps a collision far
  // below it, so hitting it means the numbers are beyond what the integrator can do.
  gsl_odeiv2_driver_set_nmax(drv.get(), 100000);
  const auto advance = [&](double t, const double y0[2], double to, double out[2]) {
    out[0] = y0[0];
    out[1] = y0[1];
    gsl_odeiv2_driver_reset(drv.get());
    check_gsl(gsl_odeiv2_driver_apply(drv.get(), &t, to, out), "The Hertz collision integration",
              "check kn, gamma_n and v.");
  };
  // March in small fixed output steps, then bisect the last one for the exit time.
  double t = 0, y[2] = {0, in.v};
  const double step = r.contact_time_undamped / 2000;
  const double tmax = 1000 * r.contact_time_undamped;
  while (t < tmax) {
    double yn[2];
    advance(t, y, t + step, yn);
    if (yn[0] < 0 && t > 0) {
      double lo = 0, hi = step;
      for (int i = 0; i < 60; ++i) { // bisection on the sub-step for delta = 0
        const double mid = 0.5 * (lo + hi);
        double ym[2];
        advance(t, y, t + mid, ym);
        (ym[0] < 0 ? hi : lo) = mid;
      }
      double ye[2];
      const double te = t + hi;
      advance(t, y, te, ye);
      r.contact_time = te;
      r.restitution = std::fabs(ye[1]) / in.v;
      return;
    }
    t += step;
    y[0] = yn[0];
    y[1] = yn[1];
  }
  throw InputError("The Hertz contact does not end within 1000 undamped contact times: the "
                   "damping gamma_n is so large that the grains stick; lower gamma_n.");
}

} // namespace

double hertz_damping_number(double gamma_n, const ContactResult &r) {
  return gamma_n * std::sqrt(r.reff * r.delta_max) * r.contact_time_undamped;
}

double hertz_contact_prefactor() {
  // int_0^1 (1 - x^p)^(-1/2) dx = Gamma(1 + 1/p) Gamma(1/2) / Gamma(1/p + 1/2), p = 5/2.
  const double integral = gsl_sf_gamma(1.4) * std::sqrt(M_PI) / gsl_sf_gamma(0.9);
  return 2 * integral * std::pow(1.25, 0.4);
}

ContactResult contact(const ContactInput &in) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!(in.kn > 0) || !finite(in.kn)) throw InputError("--kn must be positive and finite.");
  if (!(in.mass > 0) || !finite(in.mass)) throw InputError("--mass must be positive and finite.");
  if (!(in.radius > 0) || !finite(in.radius))
    throw InputError("--radius must be positive and finite.");
  if (!(in.gamma_n >= 0) || !finite(in.gamma_n))
    throw InputError("--gamma-n must be finite and not negative.");
  if (!(in.warn_divisor > 0) || !(in.fail_divisor > 0) || !finite(in.warn_divisor) ||
      !finite(in.fail_divisor))
    throw InputError("The dt divisors must be positive and finite.");
  ContactResult r;
  r.meff = in.partner == Partner::Grain ? in.mass / 2 : in.mass;
  r.reff = in.partner == Partner::Wall ? in.radius : in.radius / 2;
  if (in.model == ContactModel::Hooke) {
    r.omega0 = std::sqrt(in.kn / r.meff);
    const double w2 = in.kn / r.meff - 0.25 * in.gamma_n * in.gamma_n;
    if (!(w2 > 0))
      throw InputError("The Hooke contact is overdamped ((gamma_n/2)^2 >= kn/meff): grains do not "
                       "rebound and there is no contact time; lower --gamma-n below " +
                       std::to_string(2 * r.omega0) + ".");
    r.contact_time_undamped = M_PI / r.omega0;
    r.contact_time = M_PI / std::sqrt(w2);
    r.restitution = std::exp(-0.5 * in.gamma_n * r.contact_time);
    r.delta_max = in.v / r.omega0;
  } else {
    if (!(in.v > 0) || !finite(in.v))
      throw InputError("--v (impact speed) must be positive and finite for Hertz contacts.");
    const double K = in.kn * std::sqrt(r.reff);
    r.delta_max = std::pow(5 * r.meff * in.v * in.v / (4 * K), 0.4);
    r.contact_time_undamped =
        hertz_contact_prefactor() * std::pow(r.meff * r.meff / (K * K * in.v), 0.2);
    if (in.gamma_n > 0) {
      hertz_damped(in, r);
    } else {
      r.contact_time = r.contact_time_undamped;
      r.restitution = 1;
    }
  }
  // The dashpot alone, v' = -c v with c = gamma_n (Hooke) or gamma_n sqrt(R_eff delta) (Hertz,
  // largest at the deepest overlap), is integrated stably by velocity Verlet only for c dt < 2.
  const double c =
      in.model == ContactModel::Hooke ? in.gamma_n : in.gamma_n * std::sqrt(r.reff * r.delta_max);
  r.dt_damping = c > 0 ? 2 / c : std::numeric_limits<double>::infinity();
  const double tc = std::min(r.contact_time, r.contact_time_undamped);
  r.dt_max = std::min(tc / in.warn_divisor, r.dt_damping / in.warn_divisor);
  r.dt_hard = std::min(tc / in.fail_divisor, r.dt_damping);
  return r;
}

std::string classify_dt(const ContactResult &r, double dt) {
  if (dt > r.dt_hard) return "fail";
  if (dt > r.dt_max) return "warn";
  return "ok";
}

} // namespace silo
