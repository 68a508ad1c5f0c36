// Contact time and restitution against analytic values and an independent integration.
#include "csd/errors.h"
#include "silo/contact.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// Independent check: velocity-Verlet-like RK4 of meff x'' = -F(x, x') written here, not GSL.
struct Collision {
  double time, restitution;
};
template <class Force> Collision collide(double meff, double v, double dt, Force force) {
  double x = 0, u = v, t = 0;
  auto acc = [&](double xx, double uu) { return -force(std::max(xx, 0.0), uu) / meff; };
  while (true) {
    const double k1x = u, k1u = acc(x, u);
    const double k2x = u + 0.5 * dt * k1u, k2u = acc(x + 0.5 * dt * k1x, u + 0.5 * dt * k1u);
    const double k3x = u + 0.5 * dt * k2u, k3u = acc(x + 0.5 * dt * k2x, u + 0.5 * dt * k2u);
    const double k4x = u + dt * k3u, k4u = acc(x + dt * k3x, u + dt * k3u);
    const double xn = x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (xn < 0 && t > 0) { // linear interpolation of the exit inside the last step
      const double f = x / (x - xn);
      return {t + f * dt, std::fabs(u + f * (un - u)) / v};
    }
    x = xn;
    u = un;
    t += dt;
  }
}

} // namespace

// Hooke: t_c = pi / sqrt(kn/meff - gamma^2/4), e = exp(-gamma t_c / 2), exactly.
TEST(Stability, HookeIsExact) {
  silo::ContactInput in;
  in.model = silo::ContactModel::Hooke;
  in.kn = 2e5;
  in.gamma_n = 50;
  in.mass = M_PI / 6;
  const auto r = silo::contact(in);
  const double meff = M_PI / 12;
  EXPECT_DOUBLE_EQ(r.meff, meff);
  EXPECT_NEAR(r.contact_time, M_PI / std::sqrt(2e5 / meff - 625.0), 1e-15);
  EXPECT_NEAR(r.restitution, std::exp(-25.0 * r.contact_time), 1e-15);
  EXPECT_DOUBLE_EQ(r.dt_max, std::min(r.contact_time, r.contact_time_undamped) / 50);
  // And the same from integrating the equation of motion.
  const auto c = collide(meff, 1.0, r.contact_time / 20000,
                         [&](double d, double u) { return 2e5 * d + meff * 50 * u; });
  EXPECT_NEAR(c.time, r.contact_time, 1e-4 * r.contact_time);
  EXPECT_NEAR(c.restitution, r.restitution, 1e-4);
}

// 2 int_0^1 dx/sqrt(1 - x^2.5) (5/4)^(2/5), by quadrature with x = 1 - s^2 (removes the
// endpoint singularity): dx = -2s ds.
TEST(Stability, HertzPrefactor) {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n, x = 1 - s * s;
    sum += 2 * s / std::sqrt(1 - std::pow(x, 2.5)) / n;
  }
  EXPECT_NEAR(silo::hertz_contact_prefactor(), 2 * sum * std::pow(1.25, 0.4), 1e-6);
  EXPECT_NEAR(silo::hertz_contact_prefactor(), 3.2180655, 1e-6);
}

TEST(Stability, HertzAgainstDirectIntegration) {
  for (double gamma : {0.0, 158.0, 2000.0}) {
    silo::ContactInput in;
    in.model = silo::ContactModel::Hertz;
    in.kn = 2e5;
    in.gamma_n = gamma;
    in.v = 3.0;
    const auto r = silo::contact(in);
    const double meff = M_PI / 12, reff = 0.25;
    const auto c = collide(meff, 3.0, r.contact_time_undamped / 20000, [&](double d, double u) {
      return std::sqrt(reff * d) * (2e5 * d + meff * gamma * u);
    });
    EXPECT_NEAR(c.time, r.contact_time, 1e-4 * r.contact_time) << "gamma " << gamma;
    EXPECT_NEAR(c.restitution, r.restitution, 1e-4) << "gamma " << gamma;
    if (gamma > 0) {
      EXPECT_LT(r.restitution, 1.0);
    }
  }
}

TEST(Stability, HertzUndampedFormula) {
  silo::ContactInput in;
  in.kn = 1e6;
  in.v = 2.0;
  in.partner = silo::Partner::Wall; // meff = m, R_eff = R
  const auto r = silo::contact(in);
  const double K = 1e6 * std::sqrt(0.5), m = M_PI / 6;
  EXPECT_NEAR(r.delta_max, std::pow(5 * m * 4 / (4 * K), 0.4), 1e-15);
  EXPECT_NEAR(r.contact_time, 3.2180655 * std::pow(m * m / (K * K * 2), 0.2),
              1e-6 * r.contact_time);
}

TEST(Stability, Classification) {
  silo::ContactInput in;
  in.model = silo::ContactModel::Hooke;
  in.kn = 1e4;
  const auto r = silo::contact(in);
  EXPECT_EQ(silo::classify_dt(r, r.contact_time / 60), "ok");
  EXPECT_EQ(silo::classify_dt(r, r.contact_time / 30), "warn");
  EXPECT_EQ(silo::classify_dt(r, r.contact_time / 5), "fail");
  in.warn_divisor = 100;
  EXPECT_DOUBLE_EQ(silo::contact(in).dt_max, r.contact_time / 100);
}

// The dashpot's own limit: velocity Verlet on v' = -c v is stable for c dt < 2; with strong
// damping it, not the contact time, bounds the time step.
TEST(Stability, DampingLimit) {
  silo::ContactInput in;
  in.model = silo::ContactModel::Hooke;
  in.kn = 1e4;
  in.gamma_n = 50;
  const auto hooke = silo::contact(in);
  EXPECT_DOUBLE_EQ(hooke.dt_damping, 2.0 / 50);
  in.model = silo::ContactModel::Hertz;
  in.kn = 2e8;
  in.gamma_n = 1e4;
  in.v = 1;
  const auto hertz = silo::contact(in);
  EXPECT_DOUBLE_EQ(hertz.dt_damping, 2.0 / (1e4 * std::sqrt(hertz.reff * hertz.delta_max)));
  EXPECT_DOUBLE_EQ(hertz.dt_hard, // the contact time binds
                   std::min(hertz.contact_time, hertz.contact_time_undamped) /
                       silo::kDtFailDivisor);
  // very soft and heavily damped (damping number 60, below the cap of 100): the dashpot binds
  in.kn = 1e3;
  in.gamma_n = 3.3e3;
  const auto soft = silo::contact(in);
  EXPECT_DOUBLE_EQ(soft.dt_hard, soft.dt_damping);
  EXPECT_DOUBLE_EQ(soft.dt_max, soft.dt_damping / silo::kDtWarnDivisor);
}

TEST(Stability, BadInput) {
  silo::ContactInput in;
  in.model = silo::ContactModel::Hooke;
  in.kn = 100;
  in.gamma_n = 1000;
  try {
    silo::contact(in);
    FAIL();
  } catch (const csd::InputError &e) {
    EXPECT_NE(std::string(e.what()).find("overdamped"), std::string::npos);
  }
  in.kn = -1;
  EXPECT_THROW(silo::contact(in), csd::InputError);
}
