// Contact duration, restitution and time-step limits of LAMMPS's granular normal contacts, so a
// time step can be checked before running. Dependency-light on purpose (GSL only): the LAMMPS
// plugin's stability guard uses the same formulas.
//
// Units: those of the LAMMPS input (reduced: d = 1, rho = 1, g = 1; time in sqrt(d/g)).
//
// Hooke (pair gran/hooke[/history]): F = kn delta - meff gamma_n v_n, so
//   omega0 = sqrt(kn / meff), t_c = pi / sqrt(omega0^2 - (gamma_n/2)^2), e = exp(-gamma_n t_c/2).
// Hertz (pair gran/hertz/history): F = sqrt(R_eff delta) (kn delta - meff gamma_n v_n). Undamped,
//   F = K delta^(3/2) with K = kn sqrt(R_eff); energy conservation gives
//   delta_max = (5 meff v^2 / (4 K))^(2/5) and
//   t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2))
//       = 2 * 1.4716376 * (5/4)^(2/5) * (meff^2 / (K^2 v))^(1/5) = 3.2180655 (meff^2/(K^2
//       v))^(1/5).
//   (The often-quoted 2.94 is 2 * 1.4716 alone, i.e. the prefactor of (delta_max / v); the 2.87 of
//   textbooks goes with K = (4/3) E* sqrt(R).) The damped contact (t_c and e) has no closed form:
//   we integrate meff delta'' = -F(delta, delta') with GSL's odeiv2 from delta = 0, delta' = v
//   until delta < 0 again.
// Pair partners: two equal grains give meff = m/2, R_eff = R/2; a frozen grain (fix freeze or
// an obstacle atom that is not integrated) meff = m, R_eff = R/2; a flat wall meff = m, R_eff = R.
#pragma once

#include <string>

namespace silo {

enum class ContactModel { Hooke, Hertz };
enum class Partner { Grain, FrozenGrain, Wall };

// dt_max = t_c / kDtWarnDivisor is the bound we recommend (and warn above); above
// t_c / kDtFailDivisor the guard refuses to run. Measured with LAMMPS's velocity Verlet on an
// undamped head-on Hertz collision (kn = 2e5 and 2e8, v = 1; docs/stability/collision.csv), the
// relative kinetic-energy error after one contact is 2.1e-2 at t_c/5, 1.9e-3 at t_c/10, 4.5e-4
// at t_c/15, 1.7e-4 at t_c/20, 6.8e-6 at t_c/50 and 6e-7 at t_c/100: 50 steps per contact make
// the error of a collision negligible next to the damping (1 - e^2 = 8 % at the paper's
// e = 0.96), while below 15 a grain in a dense pile (thousands of contacts per time unit)
// accumulates errors comparable to the dissipation itself.
constexpr double kDtWarnDivisor = 50;
constexpr double kDtFailDivisor = 15;

// The Hertz damping as a number: gamma_n sqrt(R_eff delta_max) t_c (largest dashpot rate times
// the undamped contact time). Above kMaxHertzDamping contact() refuses the input: grains then
// do not rebound (kn = 2e5, v = 1: e = 0.068 at 7.6, 4e-4 at 23, 9e-7 at 76) and the damped
// contact equation becomes too stiff for the explicit integrator (0.4 s at 76, 4 s at 760,
// minutes for --gamma-n 1e12 before this cap).
constexpr double kMaxHertzDamping = 100;

struct ContactInput {
  ContactModel model = ContactModel::Hertz;
  double kn = 2e5;    // normal stiffness (force/length for Hooke, force/length^2 for Hertz)
  double gamma_n = 0; // normal damping (1/time)
  double mass = 0.5235987755982988; // grain mass (pi/6 rho d^3)
  double radius = 0.5;              // grain radius (d/2)
  Partner partner = Partner::Grain;
  double v = 1.0; // normal impact speed (Hertz only; sqrt(g d) in reduced units)
  double warn_divisor = kDtWarnDivisor;
  double fail_divisor = kDtFailDivisor;
};

struct ContactResult {
  double meff = 0, reff = 0;
  double omega0 = 0;       // Hooke: sqrt(kn/meff), 1/time; Hertz: 0
  double contact_time = 0; // damped contact duration (time)
  double contact_time_undamped = 0;
  double restitution = 1; // e = rebound speed / impact speed
  double delta_max = 0;   // largest overlap (length), undamped
  double dt_damping = 0;  // 2 / (largest dashpot rate): velocity Verlet's stability limit (time)
  double dt_max = 0;      // min(t_c, dt_damping) / warn_divisor: recommended largest time step
  double dt_hard = 0;     // min(t_c / fail_divisor, dt_damping): beyond this, refuse
};

// Throws InputError for non-positive or non-finite kn, mass, radius or v, negative damping, an
// overdamped Hooke contact (no rebound: (gamma_n/2)^2 >= kn/meff) or a Hertz damping number
// above kMaxHertzDamping; NumericalError when the collision integration fails.
ContactResult contact(const ContactInput &in);

// gamma_n sqrt(R_eff delta_max) t_c for r's meff, R_eff, delta_max and undamped contact time.
double hertz_damping_number(double gamma_n, const ContactResult &r);

// Classifies a time step: "ok", "warn" (dt > dt_max) or "fail" (dt > dt_hard).
std::string classify_dt(const ContactResult &r, double dt);

// The Hertz prefactor 2 int_0^1 dx/sqrt(1 - x^(5/2)) (5/4)^(2/5) = 3.2180655.
double hertz_contact_prefactor();

} // namespace silo
