// Convective numerical fluxes (Roe, HLLC, AUSM+-up) on moving, area-weighted dual faces:
// consistency with the exact flux, conservation, upwinding, contacts, rotational invariance,
// scaling, robustness at Mach 20 and near vacuum, run-time dispatch, and bitwise agreement of
// the device and host evaluations.
#include "kernels/execution_spaces.hpp"
#include "kernels/riemann/flux_scheme.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

using namespace redyn::kernels;

namespace {

const IdealGas gas{1.4};

using Schemes = std::tuple<RoeFlux, HllcFlux, AusmPlusUpFlux>;

/// Platform-independent uniform doubles from a fixed-seed engine (std::uniform_real_distribution
/// differs between standard libraries).
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}
  double unit() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, unit()); }
  double normal() {
    const double r = std::sqrt(-2.0 * std::log(1.0 - unit()));
    return r * std::cos(6.283185307179586 * unit());
  }
  template <int Dim>
  Vector<Dim> direction() {
    Vector<Dim> d;
    double norm2 = 0.0;
    while (norm2 < 1e-6) {
      norm2 = 0.0;
      for (int k = 0; k < Dim; ++k) {
        d[k] = normal();
        norm2 += d[k] * d[k];
      }
    }
    const double norm = std::sqrt(norm2);
    for (int k = 0; k < Dim; ++k) {
      d[k] /= norm;
    }
    return d;
  }

 private:
  std::mt19937_64 m_engine;
};

template <int Dim>
struct Face {
  Vector<Dim> n;
  double speed;  // area-weighted: x_t . n
};

template <int Dim>
Face<Dim> random_face(Random& random) {
  const Vector<Dim> d = random.direction<Dim>();
  const double area = random.log_uniform(1e-3, 1e3);
  Face<Dim> f;
  for (int k = 0; k < Dim; ++k) {
    f.n[k] = area * d[k];
  }
  f.speed = random.uniform(-2.0, 2.0) * area;
  return f;
}

template <int Dim>
double area_of(const Vector<Dim>& n) {
  return std::sqrt(dot(n, n));
}

/// A state with density and pressure in [0.05, 20] and speed up to max_mach sound speeds in a
/// random direction.
template <int Dim>
Primitive<Dim> random_state(Random& random, double max_mach) {
  Primitive<Dim> w;
  w.rho = random.log_uniform(0.05, 20.0);
  w.p = random.log_uniform(0.05, 20.0);
  const double c = gas.sound_speed(w.rho, w.p);
  const Vector<Dim> d = random.direction<Dim>();
  const double speed = random.uniform(0.0, max_mach) * c;
  for (int k = 0; k < Dim; ++k) {
    w.u[k] = speed * d[k];
  }
  return w;
}

/// A state whose normal velocity relative to the face is `mach` sound speeds (sign included),
/// with a random tangential velocity of up to one sound speed.
template <int Dim>
Primitive<Dim> state_with_relative_mach(Random& random, const Face<Dim>& face, double mach) {
  Primitive<Dim> w = random_state<Dim>(random, 1.0);
  const double area = area_of(face.n);
  const double c = gas.sound_speed(w.rho, w.p);
  const double vn = normal_velocity(w, face.n) / area;
  const double target = mach * c + face.speed / area;
  for (int k = 0; k < Dim; ++k) {
    w.u[k] += (target - vn) * face.n[k] / area;
  }
  return w;
}

template <int Dim>
double relative_mach(const Primitive<Dim>& w, const Face<Dim>& face) {
  const double area = area_of(face.n);
  return (normal_velocity(w, face.n) - face.speed) / area / gas.sound_speed(w.rho, w.p);
}

template <int Dim>
std::array<double, Dim + 2> components(const Conservative<Dim>& f) {
  std::array<double, Dim + 2> c{};
  c[0] = f.rho;
  for (int k = 0; k < Dim; ++k) {
    c[1 + k] = f.m[k];
  }
  c[Dim + 1] = f.E;
  return c;
}

/// Size of the terms a flux through (n, s) is made of, per component: what "relative" error
/// means for a flux whose components may cancel to zero. Advection and upwind dissipation
/// scale with (|u| + c)|n| + |s|, pressure terms with p |n| and p |s|.
template <int Dim>
std::array<double, Dim + 2> flux_scale(const Primitive<Dim>& w, const Vector<Dim>& n, double s) {
  const double area = area_of(n);
  const double speed_u = std::sqrt(2.0 * kinetic_energy_density(w) / w.rho);
  const double wave = (speed_u + gas.sound_speed(w.rho, w.p)) * area + std::abs(s);
  const Conservative<Dim> q = to_conservative(w, gas);
  std::array<double, Dim + 2> scale{};
  scale[0] = w.rho * wave;
  for (int k = 0; k < Dim; ++k) {
    scale[1 + k] = w.rho * speed_u * wave + w.p * area;
  }
  scale[Dim + 1] = (q.E + w.p) * wave + w.p * std::abs(s);
  return scale;
}

template <int Dim>
std::array<double, Dim + 2> flux_scale(const Primitive<Dim>& a, const Primitive<Dim>& b,
                                       const Vector<Dim>& n, double s) {
  std::array<double, Dim + 2> scale = flux_scale(a, n, s);
  const std::array<double, Dim + 2> other = flux_scale(b, n, s);
  for (int v = 0; v < Dim + 2; ++v) {
    scale[v] += other[v];
  }
  return scale;
}

template <int Dim>
double scaled_error(const Conservative<Dim>& f, const Conservative<Dim>& g,
                    const std::array<double, Dim + 2>& scale) {
  const auto a = components(f);
  const auto b = components(g);
  double worst = 0.0;
  for (int v = 0; v < Dim + 2; ++v) {
    worst = std::fmax(worst, std::abs(a[v] - b[v]) / scale[v]);
  }
  return worst;
}

template <int Dim>
bool exactly_equal(const Conservative<Dim>& f, const Conservative<Dim>& g) {
  return components(f) == components(g);
}

/// The bit patterns of a flux (a bitwise comparison that also tells -0 from +0).
template <int Dim>
std::array<std::uint64_t, Dim + 2> bits(const Conservative<Dim>& f) {
  std::array<std::uint64_t, Dim + 2> b{};
  const auto c = components(f);
  for (int v = 0; v < Dim + 2; ++v) {
    b[v] = std::bit_cast<std::uint64_t>(c[v]);
  }
  return b;
}

template <int Dim>
bool all_finite(const Conservative<Dim>& f) {
  for (const double x : components(f)) {
    if (!std::isfinite(x)) {
      return false;
    }
  }
  return true;
}

template <int Dim>
std::string describe(const Primitive<Dim>& w) {
  std::ostringstream s;
  s.precision(17);
  s << "rho=" << w.rho << " p=" << w.p << " u=(";
  for (int k = 0; k < Dim; ++k) {
    s << (k ? "," : "") << w.u[k];
  }
  s << ")";
  return s.str();
}

std::string describe(const RoeFlux& f) {
  return "roe(entropy_fix=" + std::to_string(f.entropy_fix) +
         ", linear_wave_fix=" + std::to_string(f.linear_wave_fix) + ")";
}
std::string describe(const HllcFlux&) { return "hllc"; }
std::string describe(const AusmPlusUpFlux& f) {
  return "ausm+up(mach_infinity=" + std::to_string(f.mach_infinity) + ")";
}

/// The parameter sets every property is checked with: defaults, no entropy fix, a large fix;
/// AUSM+-up without and with the low-speed scaling active.
template <class Flux>
std::vector<Flux> configurations() {
  if constexpr (std::is_same_v<Flux, RoeFlux>) {
    return {RoeFlux{}, RoeFlux{0.0}, RoeFlux{0.3}, RoeFlux{0.1, 0.2}};
  } else if constexpr (std::is_same_v<Flux, HllcFlux>) {
    return {HllcFlux{}};
  } else {
    AusmPlusUpFlux low_speed;
    low_speed.mach_infinity = 0.05;
    AusmPlusUpFlux vanishing;
    vanishing.mach_infinity = 0.0;
    return {AusmPlusUpFlux{}, low_speed, vanishing};
  }
}

constexpr int samples = 4000;
constexpr double round_off = 1e-13;

/// Round-off tolerance of a scheme: AUSM+-up's pressure diffusion has the gain K_p / f_a, which
/// amplifies the rounding of the velocities by up to 1 / f_a(M_inf) at low speeds.
template <class Flux>
double tolerance(const Flux& flux) {
  if constexpr (std::is_same_v<Flux, AusmPlusUpFlux>) {
    const double m = std::fmin(1.0, std::fmax(flux.mach_infinity, flux.minimum_mach_infinity));
    return round_off / (m * (2.0 - m));
  } else {
    return round_off;
  }
}

/// Runs check<Dim>(flux) for every configuration of Flux and Dim = 2, 3.
template <class Flux, class Check>
void for_each_configuration(Check&& check) {
  for (const Flux& flux : configurations<Flux>()) {
    INFO(describe(flux));
    check(flux, std::integral_constant<int, 2>());
    check(flux, std::integral_constant<int, 3>());
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("the flux of two equal states is the exact Euler flux", "[unit]", Schemes) {
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(11 + Dim);
    double worst = 0.0;
    int exact = 0;
    for (int i = 0; i < samples; ++i) {
      const Primitive<Dim> w = random_state<Dim>(random, 4.0);
      const Face<Dim> face = random_face<Dim>(random);
      const Conservative<Dim> f = flux(w, w, face.n, gas, face.speed);
      const Conservative<Dim> e = euler_flux(w, face.n, gas, face.speed);
      worst = std::fmax(worst, scaled_error(f, e, flux_scale(w, face.n, face.speed)));
      exact += exactly_equal(f, e);
    }
    CHECK(worst <= tolerance(flux));
    // Roe's upwind-side form has every wave strength exactly zero.
    if constexpr (std::is_same_v<TestType, RoeFlux>) {
      CHECK(exact == samples);
    }
  });
}

TEMPLATE_LIST_TEST_CASE("swapping the states and reversing the face negates the flux", "[unit]",
                        Schemes) {
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(23 + Dim);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      const Primitive<Dim> a = random_state<Dim>(random, 4.0);
      const Primitive<Dim> b = random_state<Dim>(random, 4.0);
      const Face<Dim> face = random_face<Dim>(random);
      Vector<Dim> reversed;
      for (int k = 0; k < Dim; ++k) {
        reversed[k] = -face.n[k];
      }
      const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
      Conservative<Dim> g = flux(b, a, reversed, gas, -face.speed);
      g.rho = -g.rho;
      for (int k = 0; k < Dim; ++k) {
        g.m[k] = -g.m[k];
      }
      g.E = -g.E;
      worst = std::fmax(worst, scaled_error(f, g, flux_scale(a, b, face.n, face.speed)));
    }
    CHECK(worst <= tolerance(flux));
  });
}

TEMPLATE_LIST_TEST_CASE("supersonic states are upwinded", "[unit]", Schemes) {
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(37 + Dim);
    for (const double direction : {1.0, -1.0}) {
      INFO("supersonic towards " << (direction > 0 ? "the right" : "the left"));
      double worst = 0.0;
      int one_sided = 0;
      for (int i = 0; i < samples; ++i) {
        const Face<Dim> face = random_face<Dim>(random);
        const Primitive<Dim> a =
            state_with_relative_mach(random, face, direction * random.uniform(1.0, 20.0));
        Primitive<Dim> b;
        if constexpr (std::is_same_v<TestType, AusmPlusUpFlux>) {
          // Any two supersonic states, however different.
          b = state_with_relative_mach(random, face, direction * random.uniform(1.0, 20.0));
        } else {
          // Neighbouring states (jumps of up to 25 %), as between the nodes of a resolved
          // supersonic region.
          b = a;
          b.rho *= random.log_uniform(0.8, 1.25);
          b.p *= random.log_uniform(0.8, 1.25);
          const double c = gas.sound_speed(a.rho, a.p);
          for (int k = 0; k < Dim; ++k) {
            b.u[k] += random.uniform(-0.1, 0.1) * c;
          }
          if (direction * relative_mach(b, face) < 1.0) {
            continue;
          }
        }
        const Primitive<Dim>& upwind = direction > 0 ? a : b;
        const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
        const Conservative<Dim> e = euler_flux(upwind, face.n, gas, face.speed);
        if constexpr (std::is_same_v<TestType, AusmPlusUpFlux>) {
          // M_L, M_R >= 1 on a_1/2 for every such pair, so mdot = a_1/2 M_L rho_L: exact up to
          // the rounding of (v_L / a_1/2) a_1/2.
          worst = std::fmax(worst, scaled_error(f, e, flux_scale(a, b, face.n, face.speed)));
          ++one_sided;
        } else {
          // Bitwise one-sided exactly when the Roe-averaged acoustic wave also runs with the
          // flow: HLLC needs S_L >= 0 (S_R <= 0), Roe v~ - c~ >= delta (v~ + c~ <= -delta).
          const auto unit = riemann::unit_face(face.n, face.speed);
          const auto roe = riemann::roe_average(a, b, gas);
          const double v = dot(roe.u, unit.normal) - unit.speed;
          double band = 0.0;
          if constexpr (std::is_same_v<TestType, RoeFlux>) {
            band = flux.entropy_fix * (std::abs(v) + roe.c);
          }
          const bool roe_supersonic = direction * v - roe.c >= band;
          if (roe_supersonic) {
            INFO("left " << describe(a) << ", right " << describe(b));
            REQUIRE(exactly_equal(f, e));
            ++one_sided;
          }
        }
      }
      CHECK(worst <= tolerance(flux));
      CHECK(one_sided >= samples / 2);
    }
  });
}

TEST_CASE("both-supersonic states with a strong pressure jump: Roe and HLLC see the left wave",
          "[unit]") {
  // Mach 1.5 on both sides, but p_R / p_L = 1e4: the Roe average is subsonic (v~ - c~ < 0), as
  // is the exact Riemann solution, which has a left-running shock. Only the flux-vector
  // splitting AUSM+-up is one-sided for every pair of supersonic states.
  const Primitive<2> left{1.0, {1.5, 0.0}, 1.0 / 1.4};
  const Primitive<2> right{1.0, {150.0, 0.0}, 1e4 / 1.4};
  const Vector<2> n{{1.0, 0.0}};
  const Conservative<2> upwind = euler_flux(left, n, gas);
  const auto roe = riemann::roe_average(left, right, gas);
  REQUIRE(roe.u[0] - roe.c < 0.0);
  CHECK(std::abs(roe_flux(left, right, n, gas).rho - upwind.rho) > 0.1 * upwind.rho);
  CHECK(std::abs(hllc_flux(left, right, n, gas).rho - upwind.rho) > 0.1 * upwind.rho);
  CHECK(scaled_error(ausm_plus_up_flux(left, right, n, gas), upwind,
                     flux_scale(left, right, n, 0.0)) <= round_off);
}

TEMPLATE_LIST_TEST_CASE("a stationary contact carries no mass flux", "[unit]", Schemes) {
  // Equal pressure, zero normal velocity relative to the face, different density and
  // tangential velocity. All three schemes resolve it: F = (0, p n, p s), the pressure force
  // and its work on the moving face. AUSM+-up too: M_L = M_R = 0 gives M^+_(4) + M^-_(4) = 0,
  // M_p = 0 and P^+_(5) = P^-_(5) = 1/2, exactly.
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    if constexpr (std::is_same_v<TestType, RoeFlux>) {
      if (flux.linear_wave_fix != 0.0) {
        return;  // smears contacts by design (next test)
      }
    }
    {
      // Fixed axis-aligned face: exact.
      Vector<Dim> n{};
      n[0] = 2.0;
      Primitive<Dim> a{0.3, {}, 1.7};
      Primitive<Dim> b{4.5, {}, 1.7};
      a.u[1] = 0.9;
      b.u[1] = -2.5;
      const Conservative<Dim> f = flux(a, b, n, gas, 0.0);
      CHECK(f.rho == 0.0);
      for (int k = 0; k < Dim; ++k) {
        CHECK(f.m[k] == 1.7 * n[k]);
      }
      CHECK(f.E == 0.0);
    }
    {
      // Random moving faces: to round-off.
      Random random(53 + Dim);
      double worst = 0.0;
      for (int i = 0; i < samples; ++i) {
        const Face<Dim> face = random_face<Dim>(random);
        Primitive<Dim> a = state_with_relative_mach(random, face, 0.0);
        Primitive<Dim> b = state_with_relative_mach(random, face, 0.0);
        b.p = a.p;
        Conservative<Dim> expected;
        expected.rho = 0.0;
        for (int k = 0; k < Dim; ++k) {
          expected.m[k] = a.p * face.n[k];
        }
        expected.E = a.p * face.speed;
        const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
        worst = std::fmax(worst, scaled_error(f, expected, flux_scale(a, b, face.n, face.speed)));
      }
      CHECK(worst <= tolerance(flux));
    }
  });
}

namespace {

/// Roe's flux in the textbook form (F_L + F_R)/2 - |n|/2 sum_k |lambda_k| alpha_k r_k with
/// Harten's smoothing on the acoustic waves (delta_a) and on the entropy and shear waves
/// (delta_l): an independent reference for RoeFlux.
template <int Dim>
Conservative<Dim> textbook_roe(const Primitive<Dim>& l, const Primitive<Dim>& r,
                               const Vector<Dim>& n, double speed, double fix_a, double fix_l) {
  const auto face = riemann::unit_face(n, speed);
  const auto roe = riemann::roe_average(l, r, gas);
  const double un = dot(roe.u, face.normal);
  const double v = un - face.speed;
  const double c = roe.c;
  const double dp = r.p - l.p;
  double dun = 0.0;
  for (int k = 0; k < Dim; ++k) dun += (r.u[k] - l.u[k]) * face.normal[k];
  const double la = riemann::harten_abs(v - c, fix_a * (std::abs(v) + c));
  const double lb = riemann::harten_abs(v + c, fix_a * (std::abs(v) + c));
  const double lv = riemann::harten_abs(v, fix_l * (std::abs(v) + c));
  const double a1 = la * (dp - roe.rho * c * dun) / (2 * c * c);
  const double a3 = lb * (dp + roe.rho * c * dun) / (2 * c * c);
  const double a2 = lv * ((r.rho - l.rho) - dp / (c * c));
  const Conservative<Dim> fl = euler_flux(l, n, gas, speed);
  const Conservative<Dim> fr = euler_flux(r, n, gas, speed);
  const double half_area = 0.5 * face.area;
  double q2 = 0.0, u_dut = 0.0;
  Vector<Dim> dut;
  for (int k = 0; k < Dim; ++k) {
    q2 += roe.u[k] * roe.u[k];
    dut[k] = r.u[k] - l.u[k] - dun * face.normal[k];
    u_dut += roe.u[k] * dut[k];
  }
  Conservative<Dim> f;
  f.rho = 0.5 * (fl.rho + fr.rho) - half_area * (a1 + a2 + a3);
  for (int k = 0; k < Dim; ++k) {
    f.m[k] = 0.5 * (fl.m[k] + fr.m[k]) -
             half_area * (a1 * (roe.u[k] - c * face.normal[k]) + a2 * roe.u[k] +
                          lv * roe.rho * dut[k] + a3 * (roe.u[k] + c * face.normal[k]));
  }
  f.E = 0.5 * (fl.E + fr.E) - half_area * (a1 * (roe.H - c * un) + a2 * 0.5 * q2 +
                                           lv * roe.rho * u_dut + a3 * (roe.H + c * un));
  return f;
}

}  // namespace

TEST_CASE("Roe's flux is the textbook form with the fix on the acoustic and the linear waves",
          "[unit]") {
  // Subsonic neighbouring states on random moving faces, many with |v~| inside the linear-wave
  // band; with linear_wave_fix = 0 the entropy and shear waves keep |v~|.
  for (const RoeFlux flux : {RoeFlux{0.1, 0.0}, RoeFlux{0.1, 0.2}, RoeFlux{0.0, 0.5}}) {
    INFO(describe(flux));
    Random random(71);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      const Face<3> face = random_face<3>(random);
      const Primitive<3> a = state_with_relative_mach(random, face, random.uniform(-0.3, 0.3));
      Primitive<3> b = state_with_relative_mach(random, face, random.uniform(-0.3, 0.3));
      b.p = a.p * random.log_uniform(0.8, 1.25);
      const Conservative<3> f = flux(a, b, face.n, gas, face.speed);
      const Conservative<3> e =
          textbook_roe(a, b, face.n, face.speed, flux.entropy_fix, flux.linear_wave_fix);
      worst = std::fmax(worst, scaled_error(f, e, flux_scale(a, b, face.n, face.speed)));
    }
    CHECK(worst <= 1e-12);
  }
}

TEST_CASE("the linear-wave fix diffuses a stationary contact and a shear layer", "[unit]") {
  // v~ = 0, equal pressure: |v~| becomes delta_l / 2 = linear_wave_fix c~ / 2, so the mass flux
  // is -|n| delta_l (rho_R - rho_L) / 4 and the tangential momentum flux
  // -|n| delta_l rho~ (u_t,R - u_t,L) / 4 (both 0 without the fix).
  const Vector<2> n{{2.0, 0.0}};
  const Primitive<2> a{0.5, {0.0, 0.3}, 1.0};
  const Primitive<2> b{2.0, {0.0, -0.4}, 1.0};
  const RoeFlux flux{0.1, 0.2};
  const auto roe = riemann::roe_average(a, b, gas);
  const double delta = 0.2 * roe.c;
  const Conservative<2> f = flux(a, b, n, gas);
  CHECK(std::abs(f.rho / (-2.0 * delta * 1.5 / 4) - 1) <= 1e-14);
  CHECK(std::abs((f.m[1] - f.rho * roe.u[1]) / (2.0 * delta * roe.rho * 0.7 / 4) - 1) <= 1e-13);
  CHECK(std::abs(f.m[0] - 2.0) <= 1e-14);
  const Conservative<2> plain = RoeFlux{0.1, 0.0}(a, b, n, gas);
  CHECK(plain.rho == 0.0);
  CHECK(plain.m[1] == 0.0);
}

TEMPLATE_LIST_TEST_CASE("the dissipation has the physical sign", "[unit]", Schemes) {
  // At rest relative to the face: a pressure jump pushes mass from high to low pressure (for
  // AUSM+-up that is the pressure diffusion M_p alone). Mirror-symmetric subsonic streams:
  // no mass flux, and the face pressure rises when they collide and falls when they recede.
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(61 + Dim);
    int pushed = 0;
    int symmetric = 0;
    int compressed = 0;
    for (int i = 0; i < samples; ++i) {
      const Face<Dim> face = random_face<Dim>(random);
      const double area = area_of(face.n);
      Primitive<Dim> a = state_with_relative_mach(random, face, 0.0);
      Primitive<Dim> b = state_with_relative_mach(random, face, 0.0);
      b.rho = a.rho * random.log_uniform(0.5, 2.0);
      b.p = a.p * random.log_uniform(1.01, 3.0);
      if constexpr (std::is_same_v<TestType, RoeFlux>) {
        // The linear-wave fix diffuses density jumps too, so the pressure jump decides the
        // sign only between states of (nearly) the same entropy.
        if (flux.linear_wave_fix != 0.0) b.rho = a.rho * std::pow(b.p / a.p, 1.0 / gas.gamma);
      }
      pushed += flux(a, b, face.n, gas, face.speed).rho < 0.0;
      pushed += flux(b, a, face.n, gas, face.speed).rho > 0.0;

      const double mach = random.uniform(0.01, 0.9);
      const double sign = random.unit() < 0.5 ? 1.0 : -1.0;  // collide or recede
      a = state_with_relative_mach(random, face, sign * mach);
      b = a;
      // Mirror a in the face plane (in the face's frame).
      const double v = (normal_velocity(a, face.n) - face.speed) / area;
      for (int k = 0; k < Dim; ++k) {
        b.u[k] -= 2.0 * v * face.n[k] / area;
      }
      const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
      const auto scale = flux_scale(a, b, face.n, face.speed);
      symmetric += std::abs(f.rho) <= tolerance(flux) * scale[0];
      double normal_force = 0.0;
      for (int k = 0; k < Dim; ++k) {
        normal_force += f.m[k] * face.n[k] / area;
      }
      compressed += sign * (normal_force - a.p * area) > 0.0;
    }
    CHECK(pushed == 2 * samples);
    CHECK(symmetric == samples);
    CHECK(compressed == samples);
  });
}

namespace {

template <int Dim>
using Rotation = std::array<std::array<double, Dim>, Dim>;

template <int Dim>
Rotation<Dim> random_rotation(Random& random) {
  Rotation<Dim> r{};
  if constexpr (Dim == 2) {
    const double t = random.uniform(0.0, 6.283185307179586);
    r = {{{std::cos(t), -std::sin(t)}, {std::sin(t), std::cos(t)}}};
  } else {
    const Vector<4> q = random.direction<4>();
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    r = {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
  }
  return r;
}

template <int Dim>
void apply_rotation(const Rotation<Dim>& r, const double (&in)[Dim], double (&out)[Dim]) {
  for (int i = 0; i < Dim; ++i) {
    out[i] = 0.0;
    for (int j = 0; j < Dim; ++j) {
      out[i] += r[i][j] * in[j];
    }
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("rotating the states and the face rotates the momentum flux", "[unit]",
                        Schemes) {
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(67 + Dim);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      const Primitive<Dim> a = random_state<Dim>(random, 4.0);
      const Primitive<Dim> b = random_state<Dim>(random, 4.0);
      const Face<Dim> face = random_face<Dim>(random);
      const Rotation<Dim> r = random_rotation<Dim>(random);
      Primitive<Dim> ra = a;
      Primitive<Dim> rb = b;
      Vector<Dim> rn;
      apply_rotation<Dim>(r, a.u, ra.u);
      apply_rotation<Dim>(r, b.u, rb.u);
      apply_rotation<Dim>(r, face.n.v, rn.v);
      const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
      const Conservative<Dim> g = flux(ra, rb, rn, gas, face.speed);
      Conservative<Dim> expected = f;
      apply_rotation<Dim>(r, f.m, expected.m);
      worst = std::fmax(worst, scaled_error(g, expected, flux_scale(a, b, face.n, face.speed)));
    }
    CHECK(worst <= tolerance(flux));
  });
}

TEMPLATE_LIST_TEST_CASE("scaling the face area scales the flux", "[unit]", Schemes) {
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(79 + Dim);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      const Primitive<Dim> a = random_state<Dim>(random, 4.0);
      const Primitive<Dim> b = random_state<Dim>(random, 4.0);
      const Face<Dim> face = random_face<Dim>(random);
      const double lambda = random.log_uniform(1e-4, 1e4);
      Vector<Dim> scaled;
      for (int k = 0; k < Dim; ++k) {
        scaled[k] = lambda * face.n[k];
      }
      const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
      const Conservative<Dim> g = flux(a, b, scaled, gas, lambda * face.speed);
      Conservative<Dim> expected;
      expected.rho = lambda * f.rho;
      for (int k = 0; k < Dim; ++k) {
        expected.m[k] = lambda * f.m[k];
      }
      expected.E = lambda * f.E;
      worst = std::fmax(worst,
                        scaled_error(g, expected, flux_scale(a, b, scaled, lambda * face.speed)));
    }
    CHECK(worst <= tolerance(flux));
  });
}

TEMPLATE_LIST_TEST_CASE("a moving face sees the states in its own frame (Galilean invariance)",
                        "[unit]", Schemes) {
  // Boosting both states by w and moving the face with the normal part of w,
  // s = w . n, must give the fixed-face flux of the unboosted states seen from the moving frame:
  // F'_rho = F_rho, F'_m = F_m + w F_rho, F'_E = F_E + w . F_m + |w|^2 / 2 F_rho. This checks
  // the relative normal velocity in the wave speeds and the pressure work p s on the face, and
  // that a tangential boost changes nothing else.
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(89 + Dim);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      const Primitive<Dim> a = random_state<Dim>(random, 4.0);
      const Primitive<Dim> b = random_state<Dim>(random, 4.0);
      const Face<Dim> face = random_face<Dim>(random);
      const Vector<Dim> d = random.direction<Dim>();
      const double boost = random.uniform(0.0, 3.0);
      Vector<Dim> w;
      for (int k = 0; k < Dim; ++k) {
        w[k] = boost * d[k];
      }
      Primitive<Dim> wa = a;
      Primitive<Dim> wb = b;
      for (int k = 0; k < Dim; ++k) {
        wa.u[k] += w[k];
        wb.u[k] += w[k];
      }
      const double s = dot(w, face.n);
      const Conservative<Dim> f = flux(a, b, face.n, gas, 0.0);
      const Conservative<Dim> g = flux(wa, wb, face.n, gas, s);
      Conservative<Dim> expected;
      expected.rho = f.rho;
      double w_dot_m = 0.0;
      for (int k = 0; k < Dim; ++k) {
        expected.m[k] = f.m[k] + w[k] * f.rho;
        w_dot_m += w[k] * f.m[k];
      }
      expected.E = f.E + w_dot_m + 0.5 * dot(w, w) * f.rho;
      worst = std::fmax(worst, scaled_error(g, expected, flux_scale(wa, wb, face.n, s)));
    }
    CHECK(worst <= tolerance(flux));
  });
}

namespace {

/// Pre- and post-shock states of a stationary normal shock of Mach number `mach` (Rankine-
/// Hugoniot), flow along +x, pre-shock rho = 1 and c = 1.
struct NormalShock {
  Primitive<3> pre;
  Primitive<3> post;
};

NormalShock normal_shock(double mach) {
  const double g = gas.gamma;
  const double m2 = mach * mach;
  NormalShock s;
  s.pre = {1.0, {mach, 0.0, 0.0}, 1.0 / g};
  const double density_ratio = (g + 1.0) * m2 / ((g - 1.0) * m2 + 2.0);
  s.post = {density_ratio,
            {mach / density_ratio, 0.0, 0.0},
            s.pre.p * (1.0 + 2.0 * g / (g + 1.0) * (m2 - 1.0))};
  return s;
}

/// The 3-D state w, flowing along x, seen in a frame rotated so that x becomes `normal`, plus
/// the velocity `shift` (a tangential component and the normal face velocity).
template <int Dim>
Primitive<Dim> place(const Primitive<3>& w, const Vector<Dim>& normal, const Vector<Dim>& shift) {
  Primitive<Dim> p;
  p.rho = w.rho;
  p.p = w.p;
  for (int k = 0; k < Dim; ++k) {
    p.u[k] = w.u[0] * normal[k] + shift[k];
  }
  return p;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Mach 20 shocks and near-vacuum states give finite fluxes", "[unit]",
                        Schemes) {
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    const NormalShock shock = normal_shock(20.0);
    const Primitive<3> vacuum{1e-6, {0.0, 0.0, 0.0}, 1e-8};
    Primitive<3> receding = shock.pre;
    receding.u[0] = -20.0;
    const std::vector<Primitive<3>> states = {shock.pre, shock.post, vacuum, receding};
    Random random(97 + Dim);
    for (int i = 0; i < 200; ++i) {
      const Face<Dim> face = random_face<Dim>(random);
      const Vector<Dim> axis = random.direction<Dim>();
      Vector<Dim> shift;
      for (int k = 0; k < Dim; ++k) {
        shift[k] = random.uniform(-20.0, 20.0) * axis[k];
      }
      for (const Primitive<3>& l : states) {
        for (const Primitive<3>& r : states) {
          const Primitive<Dim> a = place(l, axis, shift);
          const Primitive<Dim> b = place(r, axis, shift);
          const Conservative<Dim> f = flux(a, b, face.n, gas, face.speed);
          INFO("left " << describe(a) << ", right " << describe(b));
          REQUIRE(all_finite(f));
        }
      }
    }
  });
}

TEMPLATE_LIST_TEST_CASE("random extreme states give finite fluxes", "[unit]", Schemes) {
  // Densities 1e-8..1e4, pressures 1e-10..1e6, up to Mach 30 in any direction.
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    Random random(101 + Dim);
    const auto extreme = [&random]() {
      Primitive<Dim> w;
      w.rho = random.log_uniform(1e-8, 1e4);
      w.p = random.log_uniform(1e-10, 1e6);
      const double c = gas.sound_speed(w.rho, w.p);
      const Vector<Dim> d = random.direction<Dim>();
      const double speed = random.uniform(0.0, 30.0) * c;
      for (int k = 0; k < Dim; ++k) {
        w.u[k] = speed * d[k];
      }
      return w;
    };
    int finite = 0;
    for (int i = 0; i < 10 * samples; ++i) {
      const Primitive<Dim> a = extreme();
      const Primitive<Dim> b = extreme();
      const Face<Dim> face = random_face<Dim>(random);
      finite += all_finite(flux(a, b, face.n, gas, face.speed));
    }
    CHECK(finite == 10 * samples);
  });
}

TEMPLATE_LIST_TEST_CASE("a stationary Mach 20 shock aligned with a moving face is captured exactly",
                        "[unit]", Schemes) {
  // Rankine-Hugoniot states in the face's frame: F(pre, post) must be the common exact flux.
  // AUSM+-up: a_1/2 from the critical speed of the normal problem makes M_R = 1 and
  // a_1/2 M_L = v_L (Prandtl's relation); tangential velocity does not change that. HLLC: the
  // Roe average has v~ - c~ = 0 = S_L. Roe: exact only without the entropy fix, which spreads
  // a stationary shock by design.
  for_each_configuration<TestType>([](const TestType& flux, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    INFO("Dim = " << Dim);
    if constexpr (std::is_same_v<TestType, RoeFlux>) {
      if (flux.entropy_fix != 0.0) {
        return;
      }
    }
    const NormalShock shock = normal_shock(20.0);
    Random random(113 + Dim);
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      const Face<Dim> face = random_face<Dim>(random);
      const double area = area_of(face.n);
      Vector<Dim> unit;
      for (int k = 0; k < Dim; ++k) {
        unit[k] = face.n[k] / area;
      }
      // Face velocity along the normal plus an arbitrary tangential velocity.
      const Vector<Dim> t = random.direction<Dim>();
      const double tn = dot(t, unit);
      const double tangential = random.uniform(-10.0, 10.0);
      Vector<Dim> shift;
      for (int k = 0; k < Dim; ++k) {
        shift[k] = face.speed / area * unit[k] + tangential * (t[k] - tn * unit[k]);
      }
      const Primitive<Dim> pre = place(shock.pre, unit, shift);
      const Primitive<Dim> post = place(shock.post, unit, shift);
      const Conservative<Dim> f = flux(pre, post, face.n, gas, face.speed);
      const auto scale = flux_scale(pre, post, face.n, face.speed);
      worst = std::fmax(worst, scaled_error(f, euler_flux(pre, face.n, gas, face.speed), scale));
      worst = std::fmax(worst, scaled_error(f, euler_flux(post, face.n, gas, face.speed), scale));
    }
    CHECK(worst <= 1e-12);
  });
}

TEST_CASE("flux scheme names round-trip and the dispatcher picks the functor", "[unit]") {
  for (const FluxScheme scheme : all_flux_schemes) {
    CHECK(flux_scheme_from_name(to_string(scheme)) == scheme);
  }
  CHECK(flux_scheme_from_name("roe") == FluxScheme::Roe);
  CHECK(flux_scheme_from_name("hllc") == FluxScheme::Hllc);
  CHECK(flux_scheme_from_name("ausm+up") == FluxScheme::AusmPlusUp);
  CHECK_FALSE(flux_scheme_from_name("Roe").has_value());
  CHECK_FALSE(flux_scheme_from_name("ausm").has_value());
  CHECK_FALSE(flux_scheme_from_name("").has_value());

  FluxParameters parameters;
  parameters.roe.entropy_fix = 0.25;
  parameters.ausm_plus_up.mach_infinity = 0.3;
  const auto describe_chosen = [](const auto& flux) { return describe(flux); };
  CHECK(with_flux_scheme(FluxScheme::Roe, parameters, describe_chosen) == describe(parameters.roe));
  CHECK(with_flux_scheme(FluxScheme::Hllc, parameters, describe_chosen) == "hllc");
  CHECK(with_flux_scheme(FluxScheme::AusmPlusUp, parameters, describe_chosen) ==
        describe(parameters.ausm_plus_up));
  // The functor handed over is the configured one: same flux as calling it directly.
  const Primitive<2> a{1.0, {0.3, 0.1}, 1.0};
  const Primitive<2> b{0.5, {-0.2, 0.4}, 0.4};
  const Vector<2> n{{0.6, 0.8}};
  const Conservative<2> f = with_flux_scheme(FluxScheme::AusmPlusUp, parameters,
                                             [&](auto flux) { return flux(a, b, n, gas, 0.1); });
  CHECK(exactly_equal(f, parameters.ausm_plus_up(a, b, n, gas, 0.1)));
  CHECK_THROWS_AS(with_flux_scheme(static_cast<FluxScheme>(7), parameters, describe_chosen),
                  std::invalid_argument);
}

namespace {

/// Device kernel: one flux per entry (a functor, not a lambda, so that it is valid CUDA in any
/// enclosing function).
template <class Flux, int Dim, class MemorySpace>
struct EvaluateFlux {
  Flux flux;
  IdealGas gas;
  Kokkos::View<const Primitive<Dim>*, MemorySpace> left;
  Kokkos::View<const Primitive<Dim>*, MemorySpace> right;
  Kokkos::View<const Vector<Dim>*, MemorySpace> normal;
  Kokkos::View<const double*, MemorySpace> speed;
  Kokkos::View<Conservative<Dim>*, MemorySpace> result;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    result(i) = flux(left(i), right(i), normal(i), gas, speed(i));
  }
};

template <class Space, class Flux, int Dim>
void check_device_matches_host(const Flux& flux) {
  constexpr int count = 4096;
  using Memory = typename Space::memory_space;
  Kokkos::View<Primitive<Dim>*, Kokkos::HostSpace> left("left", count);
  Kokkos::View<Primitive<Dim>*, Kokkos::HostSpace> right("right", count);
  Kokkos::View<Vector<Dim>*, Kokkos::HostSpace> normal("normal", count);
  Kokkos::View<double*, Kokkos::HostSpace> speed("speed", count);
  Random random(131 + Dim);
  const NormalShock shock = normal_shock(20.0);
  for (int i = 0; i < count; ++i) {
    const Face<Dim> face = random_face<Dim>(random);
    left(i) = random_state<Dim>(random, 20.0);
    right(i) = random_state<Dim>(random, 20.0);
    if (i % 4 == 0) {
      const Vector<Dim> axis = random.direction<Dim>();
      const Vector<Dim> zero{};
      left(i) = place(shock.pre, axis, zero);
      right(i) = place(shock.post, axis, zero);
    }
    normal(i) = face.n;
    speed(i) = face.speed;
  }
  EvaluateFlux<Flux, Dim, Memory> kernel{flux,
                                         gas,
                                         Kokkos::create_mirror_view_and_copy(Memory(), left),
                                         Kokkos::create_mirror_view_and_copy(Memory(), right),
                                         Kokkos::create_mirror_view_and_copy(Memory(), normal),
                                         Kokkos::create_mirror_view_and_copy(Memory(), speed),
                                         Kokkos::View<Conservative<Dim>*, Memory>("result", count)};
  Kokkos::parallel_for(REDYN_LABEL("test_riemann::evaluate_flux"),
                       Kokkos::RangePolicy<Space>(0, count), kernel);
  Space().fence();
  const auto device = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kernel.result);
  std::vector<Conservative<Dim>> host(count);
  for (int i = 0; i < count; ++i) {
    host[i] = flux(left(i), right(i), normal(i), gas, speed(i));
  }
  int identical = 0;
  for (int i = 0; i < count; ++i) {
    identical += bits(host[i]) == bits(device(i));
  }
  CHECK(identical == count);
}

template <class Space, class Flux>
void check_device_matches_host_all(const Flux& flux) {
  INFO(describe(flux));
  check_device_matches_host<Space, Flux, 2>(flux);
  check_device_matches_host<Space, Flux, 3>(flux);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("device fluxes are bitwise the host fluxes", "[unit]",
                        redyn::EnabledExecutionSpaces) {
  for (const RoeFlux& flux : configurations<RoeFlux>()) {
    check_device_matches_host_all<TestType>(flux);
  }
  for (const HllcFlux& flux : configurations<HllcFlux>()) {
    check_device_matches_host_all<TestType>(flux);
  }
  for (const AusmPlusUpFlux& flux : configurations<AusmPlusUpFlux>()) {
    check_device_matches_host_all<TestType>(flux);
  }
}
