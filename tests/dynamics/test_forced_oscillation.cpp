// Derivative extraction from forced oscillations: coefficients built from known derivatives with
// the linear model of dynamics/forced_oscillation.hpp, for pitch, plunge, the pitch + plunge
// pair and yaw at a pitched attitude, recovered to round-off; CN/CA from CL/CD; body axes from
// the flow-frame columns; measured motion; errors.
#include "dynamics/forced_oscillation.hpp"

#include "dynamics/rigid_body.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace redyn::dynamics;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Known derivatives of one coefficient.
struct Model {
  double c0, alpha, q, alphadot;
};

const Model kCm{0.01, -0.35, -2.1, -0.6};
const Model kCN{0.12, 2.4, 3.3, 1.1};
const Model kCA{0.9, 0.05, 0.2, -0.07};

/// A history of the motion with coefficients from the models (exact linear response), plus a
/// second- and third-harmonic term in Cm to check it does not leak into the first harmonic.
HistoryTable history_of(const ForcedMotion& m, bool wind_axes, const std::string& moment,
                        int periods = 3, int per_period = 120) {
  const double period = 2 * std::numbers::pi / m.omega;
  const double l2v = m.reference_length / (2 * m.speed);
  const double phi = m.phase_deg * kDeg;
  std::vector<std::string> names = {"step", "time", moment, "alpha_deg", "y"};
  if (wind_axes) {
    names.push_back("CL");
    names.push_back("CD");
  } else {
    names.push_back("CN");
    names.push_back("CA");
  }
  HistoryTable h("synthetic.csv", names);
  for (int i = 0; i <= periods * per_period; ++i) {
    const double t = 0.25 + i * period / per_period;
    const double theta = m.omega * t + phi;
    double dalpha, alphadot, q, attitude, y;
    if (m.kind == ForcedMotion::Kind::Pitch) {
      const double a = m.amplitude_deg * kDeg;
      dalpha = a * std::sin(theta);
      alphadot = a * m.omega * std::cos(theta);
      q = alphadot;
      attitude = m.mean_alpha_deg * kDeg + dalpha;
      y = 0.0;
    } else {
      const double hh = m.plunge_amplitude;
      y = hh * std::sin(theta);
      const double hdot = hh * m.omega * std::cos(theta);
      const double hddot = -hh * m.omega * m.omega * std::sin(theta);
      dalpha = -hdot / m.speed;
      alphadot = -hddot / m.speed;
      q = 0.0;
      attitude = m.mean_alpha_deg * kDeg;
    }
    const auto c = [&](const Model& x) {
      return x.c0 + x.alpha * dalpha + (x.q * q + x.alphadot * alphadot) * l2v;
    };
    const double cm = c(kCm) + 0.002 * std::cos(2 * theta) - 0.001 * std::sin(3 * theta);
    const double cn = c(kCN), ca = c(kCA);
    std::vector<double> row = {double(i), t, cm, attitude / kDeg, y};
    if (wind_axes) {
      row.push_back(cn * std::cos(attitude) - ca * std::sin(attitude));
      row.push_back(cn * std::sin(attitude) + ca * std::cos(attitude));
    } else {
      row.push_back(cn);
      row.push_back(ca);
    }
    h.add_row(row);
  }
  return h;
}

ForcedMotion pitch_motion() {
  ForcedMotion m;
  m.kind = ForcedMotion::Kind::Pitch;
  m.reference_length = 2.0;
  m.speed = 0.8;
  m.omega = 0.12;  // k = 0.15
  m.mean_alpha_deg = 5.0;
  m.amplitude_deg = 1.0;
  m.phase_deg = 30.0;
  return m;
}

ForcedMotion plunge_motion() {
  ForcedMotion m = pitch_motion();
  m.kind = ForcedMotion::Kind::Plunge;
  m.amplitude_deg = 0.0;
  m.plunge_amplitude = 0.05;
  m.phase_deg = -10.0;
  return m;
}

/// Known lateral derivatives of one body-axis coefficient (flight-mechanics signs).
struct LateralModel {
  double c0, beta, r, betadot;
};

const LateralModel kCn{0.003, 0.21, -0.8, 0.3};
const LateralModel kCl{-0.001, -0.07, 0.15, -0.05};
const LateralModel kCYside{0.002, -1.3, 0.6, -0.2};

ForcedMotion yaw_motion() {
  ForcedMotion m = pitch_motion();
  m.kind = ForcedMotion::Kind::Yaw;
  m.mean_alpha_deg = 25.0;
  m.amplitude_deg = 3.0;
  m.phase_deg = 15.0;
  return m;
}

/// A yaw history at the mean attitude alpha0 (the body pitched nose up by alpha0, the free stream
/// along x): body-axis coefficients from the linear lateral models plus a large axial and normal
/// force and a pitching moment (which the body-axis conversion must not mix into the lateral
/// ones), written as the flow-frame columns of history.csv with the attitude columns.
HistoryTable yaw_history_of(const ForcedMotion& m, int periods = 3, int per_period = 120) {
  const double period = 2 * std::numbers::pi / m.omega;
  const double l2v = m.reference_length / (2 * m.speed);
  const double phi = m.phase_deg * kDeg, a0 = m.mean_alpha_deg * kDeg;
  HistoryTable h("yaw.csv", {"step", "time", "alpha_deg", "phi_deg", "theta_deg", "psi_deg", "CX",
                             "CY", "CZ", "Cl", "Cm", "Cn"});
  for (int i = 0; i <= periods * per_period; ++i) {
    const double t = 0.25 + i * period / per_period;
    const double theta = m.omega * t + phi;
    const double a = m.amplitude_deg * kDeg;
    const double psi = a * std::sin(theta), psidot = a * m.omega * std::cos(theta);
    const double beta = -psi * std::cos(a0), betadot = -psidot * std::cos(a0);
    const auto c = [&](const LateralModel& x) {
      return x.c0 + x.beta * beta + (x.r * psidot + x.betadot * betadot) * l2v;
    };
    // Body axes of the mesh (x aft, y up): axial, normal, and side force (to the right = -z);
    // moments M = -(Cl, Cn, Cm) about x, y, z.
    const Eigen::Vector3d force_body(0.9, 0.4 + 0.01 * std::sin(theta), -c(kCYside));
    const Eigen::Vector3d moment_body(-c(kCl), -c(kCn), 0.05);
    // Euler angles (phi, theta, psi) = (0, -psi, -alpha0): pitch nose up about -z, then yaw
    // nose right about the pitched body's -y.
    const Eigen::Vector3d euler(0.0, -psi, -a0);
    const Eigen::Matrix3d r = rotation_from_euler(euler);
    const Eigen::Vector3d f = r * force_body, mm = r * moment_body;
    h.add_row(std::vector<double>{double(i), t, m.mean_alpha_deg, 0.0, -psi / kDeg, -a0 / kDeg,
                                  f.x(), f.y(), f.z(), -mm.x(), -mm.z(), -mm.y()});
  }
  return h;
}

void check_value(const Derivatives& d, const std::string& name, double want, double tol) {
  INFO(name << " = " << d.value(name) << ", want " << want);
  CHECK(std::abs(d.value(name) - want) < tol * std::max(1.0, std::abs(want)));
}

}  // namespace

TEST_CASE("Pitch oscillation: stiffness and damping sum recovered to round-off") {
  const ForcedMotion m = pitch_motion();
  CHECK(m.reduced_frequency() == Approx(0.15).epsilon(1e-15));
  for (bool wind : {true, false}) {
    for (const std::string moment : {"CM", "Cm"}) {
      INFO("CL/CD columns: " << wind << ", moment column " << moment);
      const Derivatives d = extract_derivatives(history_of(m, wind, moment), m);
      CHECK(d.motion == "pitch");
      CHECK(d.k == Approx(0.15).epsilon(1e-15));
      check_value(d, "Cm_alpha", kCm.alpha, 1e-10);
      check_value(d, "Cm_q_plus_Cm_alphadot", kCm.q + kCm.alphadot, 1e-10);
      check_value(d, "CN_alpha", kCN.alpha, 1e-10);
      check_value(d, "CN_q_plus_CN_alphadot", kCN.q + kCN.alphadot, 1e-10);
      check_value(d, "CA_alpha", kCA.alpha, 1e-10);
      check_value(d, "CA_q_plus_CA_alphadot", kCA.q + kCA.alphadot, 1e-10);
      CHECK(d.has("CL_alpha") == wind);
      CHECK(d.periods_used == 3);
      CHECK(d.periodic);
      const CoefficientResponse* cm = d.runs[0].find("Cm");
      REQUIRE(cm);
      CHECK(cm->source == moment);
      CHECK(cm->harmonics.coefficients.offset == Approx(kCm.c0).epsilon(1e-10));
      CHECK(std::abs(cm->harmonics.coefficients.harmonics[1].cosine - 0.002) < 1e-13);
      CHECK(std::abs(cm->harmonics.coefficients.harmonics[2].sine + 0.001) < 1e-13);
      CHECK(cm->harmonics.nonlinearity[0] > 0.0);
    }
  }
}

TEST_CASE("Pitch: the brief's sine-motion formulas C_alpha = b1/A, D = a1/(A k)") {
  ForcedMotion m = pitch_motion();
  m.phase_deg = 0.0;
  const Derivatives d = extract_derivatives(history_of(m, false, "CM"), m);
  const Harmonic& h1 = d.runs[0].find("Cm")->harmonics.coefficients.harmonics[0];
  const double a = m.amplitude_deg * kDeg, k = m.reduced_frequency();
  CHECK(d.value("Cm_alpha") == Approx(h1.sine / a).epsilon(1e-14));
  CHECK(d.value("Cm_q_plus_Cm_alphadot") == Approx(h1.cosine / (a * k)).epsilon(1e-14));
}

TEST_CASE("Pitch amplitude and phase measured from the alpha_deg column") {
  const ForcedMotion m = pitch_motion();
  ForcedMotion unknown = m;
  unknown.amplitude_deg = 0.0;
  const Derivatives d = extract_derivatives(history_of(m, true, "CM"), unknown);
  CHECK(d.runs[0].reference == "alpha_deg");
  check_value(d, "Cm_alpha", kCm.alpha, 1e-10);
  check_value(d, "Cm_q_plus_Cm_alphadot", kCm.q + kCm.alphadot, 1e-10);
  check_value(d, "CN_q_plus_CN_alphadot", kCN.q + kCN.alphadot, 1e-10);
}

TEST_CASE("Plunge oscillation: stiffness and C_alphadot recovered to round-off") {
  const ForcedMotion m = plunge_motion();
  const Derivatives d = extract_derivatives(history_of(m, true, "CM"), m);
  CHECK(d.motion == "plunge");
  check_value(d, "Cm_alpha", kCm.alpha, 1e-10);
  check_value(d, "Cm_alphadot", kCm.alphadot, 1e-10);
  check_value(d, "CN_alpha", kCN.alpha, 1e-10);
  check_value(d, "CN_alphadot", kCN.alphadot, 1e-10);
  CHECK_FALSE(d.has("Cm_q_plus_Cm_alphadot"));
  // Amplitude measured from the y column.
  ForcedMotion unknown = m;
  unknown.plunge_amplitude = 0.0;
  const Derivatives measured = extract_derivatives(history_of(m, true, "CM"), unknown);
  CHECK(measured.runs[0].reference == "y");
  check_value(measured, "Cm_alphadot", kCm.alphadot, 1e-10);
}

TEST_CASE("Pitch + plunge pair separates C_q from C_alphadot") {
  const ForcedMotion p = pitch_motion();
  const ForcedMotion h = plunge_motion();
  const Derivatives d =
      extract_derivatives(history_of(p, true, "Cm"), p, history_of(h, true, "Cm", 4, 90), h);
  CHECK(d.motion == "pitch_plunge");
  CHECK(d.runs.size() == 2);
  CHECK(d.periods_used == 3);
  const std::pair<const char*, Model> cases[] = {{"Cm", kCm}, {"CN", kCN}, {"CA", kCA}};
  for (const auto& [name, model] : cases) {
    const std::string n = name;
    check_value(d, n + "_alpha", model.alpha, 1e-10);
    check_value(d, n + "_alpha_plunge", model.alpha, 1e-10);
    check_value(d, n + "_q_plus_" + n + "_alphadot", model.q + model.alphadot, 1e-10);
    check_value(d, n + "_q", model.q, 1e-10);
    check_value(d, n + "_alphadot", model.alphadot, 1e-10);
  }
  // Different reduced frequencies cannot be combined.
  ForcedMotion faster = h;
  faster.omega *= 1.1;
  CHECK_THROWS_WITH(
      extract_derivatives(history_of(p, true, "Cm"), p, history_of(faster, true, "Cm"), faster),
      Catch::Contains("same reduced frequency"));
}

TEST_CASE("Yaw at a pitched attitude: body-axis Cn, Cl, CY combinations recovered to round-off") {
  const ForcedMotion m = yaw_motion();
  const double cos_a0 = std::cos(m.mean_alpha_deg * kDeg);
  const HistoryTable h = yaw_history_of(m);
  ForcedMotion measured = m;
  measured.amplitude_deg = 0.0;  // from theta_deg
  for (const ForcedMotion& motion : {m, measured}) {
    const Derivatives d = extract_derivatives(h, motion);
    INFO("yaw reference " << d.runs[0].reference);
    CHECK(d.motion == "yaw");
    CHECK(d.runs[0].reference == (motion.amplitude_deg > 0.0 ? "prescribed" : "theta_deg"));
    const std::pair<const char*, LateralModel> cases[] = {
        {"Cn", kCn}, {"Cl", kCl}, {"CY", kCYside}};
    for (const auto& [name, model] : cases) {
      const std::string n = name;
      check_value(d, n + "_beta_cos_alpha", model.beta * cos_a0, 1e-10);
      check_value(d, n + "_r_minus_" + n + "_betadot_cos_alpha", model.r - model.betadot * cos_a0,
                  1e-10);
      const CoefficientResponse* c = d.runs[0].find(n);
      REQUIRE(c);
      CHECK(c->harmonics.coefficients.offset == Approx(model.c0).epsilon(1e-10));
    }
    // Only the lateral set: the pitch-plane coefficients are not yaw derivatives.
    CHECK_FALSE(d.has("Cm_alpha"));
    CHECK(d.periodic);
    CHECK(d.normalisation.find("C_r - C_betadot cos(alpha0)") != std::string::npos);
  }
  // The sine-motion formulas: C_beta cos(alpha0) = -b1/A, C_r - C_betadot cos(alpha0) = a1/(A k).
  ForcedMotion sine = m;
  sine.phase_deg = 0.0;
  const Derivatives d = extract_derivatives(yaw_history_of(sine), sine);
  const Harmonic& h1 = d.runs[0].find("Cn")->harmonics.coefficients.harmonics[0];
  const double a = m.amplitude_deg * kDeg, k = m.reduced_frequency();
  CHECK(d.value("Cn_beta_cos_alpha") == Approx(-h1.sine / a).epsilon(1e-14));
  CHECK(d.value("Cn_r_minus_Cn_betadot_cos_alpha") == Approx(h1.cosine / (a * k)).epsilon(1e-14));
}

TEST_CASE("Yaw needs the 3-D flow-frame coefficients and the attitude") {
  const ForcedMotion m = yaw_motion();
  HistoryTable h = yaw_history_of(m);
  HistoryTable two_d("2d.csv", {"time", "CL", "CD", "CM", "alpha_deg"});
  for (int i = 0; i < 400; ++i) two_d.add_row(std::vector<double>{i * 1.0, 0.0, 0.0, 0.0, 0.0});
  CHECK_THROWS_WITH(extract_derivatives(two_d, m),
                    Catch::Contains("2d.csv") && Catch::Contains("yaw analysis") &&
                        Catch::Contains("missing: CX, CY, CZ, Cl, Cm, Cn, phi_deg"));
  ForcedMotion measured = m;
  measured.amplitude_deg = 0.0;
  HistoryTable no_attitude("n.csv", {"time", "CX"});
  for (int i = 0; i < 400; ++i) no_attitude.add_row(std::vector<double>{i * 1.0, 0.0});
  CHECK_THROWS_WITH(extract_derivatives(no_attitude, measured),
                    Catch::Contains("no yaw amplitude") && Catch::Contains("theta_deg"));
}

TEST_CASE("Forced-oscillation errors name the history and what is missing") {
  const ForcedMotion m = pitch_motion();
  HistoryTable no_time("h.csv", {"step", "CM"});
  no_time.add_row(std::vector<double>{0.0, 1.0});
  CHECK_THROWS_WITH(extract_derivatives(no_time, m),
                    Catch::Contains("h.csv") && Catch::Contains("no column 'time'"));
  HistoryTable no_coefficient("h.csv", {"time", "res_rho"});
  for (int i = 0; i < 400; ++i) no_coefficient.add_row(std::vector<double>{i * 1.0, 0.0});
  CHECK_THROWS_WITH(extract_derivatives(no_coefficient, m),
                    Catch::Contains("no coefficient column"));
  // Too few periods: 3 in the record, 3 skipped.
  HarmonicSettings s;
  s.skip_periods = 3;
  CHECK_THROWS_WITH(extract_derivatives(history_of(m, true, "CM"), m, s),
                    Catch::Contains("synthetic.csv") && Catch::Contains("periods"));
  ForcedMotion no_amplitude = m;
  no_amplitude.amplitude_deg = 0.0;
  HistoryTable plain("p.csv", {"time", "CM"});
  for (int i = 0; i < 400; ++i) plain.add_row(std::vector<double>{i * 1.0, 0.0});
  CHECK_THROWS_WITH(extract_derivatives(plain, no_amplitude), Catch::Contains("amplitude"));
}

TEST_CASE("History CSV: parse, and one clear error per kind of malformed input") {
  const HistoryTable t =
      parse_history_csv("step,time,CM\n# comment\n0,0.0,1.5\n1, 0.5 ,-2e-3\n", "ok.csv");
  CHECK(t.rows() == 2);
  CHECK(t.column("CM")[1] == -2e-3);
  CHECK(t.column("time")[1] == 0.5);
  CHECK_THROWS_WITH(parse_history_csv("step,time,CM\n0,0.0,1.5\n1,0.5,abc\n", "bad.csv"),
                    Catch::Equals("bad.csv:3: column 3 ('CM'): 'abc' is not a finite number"));
  CHECK_THROWS_WITH(parse_history_csv("step,time,CM\n0,0.0\n", "ragged.csv"),
                    Catch::Equals("ragged.csv:2: 2 values for 3 header columns"));
  CHECK_THROWS_WITH(parse_history_csv("", "empty.csv"), Catch::Contains("empty.csv: empty"));
  CHECK_THROWS_WITH(parse_history_csv("time,time\n0,0\n", "dup.csv"), Catch::Contains("twice"));
  CHECK_THROWS_WITH(parse_history_csv("time,CM\n", "header.csv"),
                    Catch::Contains("header.csv: no data rows"));
  CHECK_THROWS_WITH(parse_history_csv("time,CM\n0,nan\n", "nan.csv"),
                    Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(read_history_csv("/nonexistent/h.csv"), Catch::Contains("cannot read"));
}

TEST_CASE("Periodicity is judged on the coefficients that respond to the motion") {
  const ForcedMotion m = pitch_motion();
  const double phi = m.phase_deg * kDeg;
  HistoryTable h = history_of(m, false, "CM");
  const auto time = h.column("time");
  const double period = 2 * std::numbers::pi / m.omega;
  // An axial force that hardly responds (first harmonic 1e-8 against CN's 0.04) and drifts by
  // its own response amplitude per period: relative to itself it is not periodic at all, but
  // it carries no derivative and must not decide the verdict.
  std::vector<double> axial(time.size());
  for (std::size_t i = 0; i < time.size(); ++i) {
    axial[i] = 1e-8 * std::sin(m.omega * time[i] + phi) + 1e-8 * time[i] / period;
  }
  h.set_column("CA", axial);
  const Derivatives quiet = extract_derivatives(h, m);
  CHECK(quiet.periodic);
  // A drifting pitching moment (which does respond) is not periodic.
  std::vector<double> moment(time.begin(), time.end());
  const auto cm = h.column("CM");
  for (std::size_t i = 0; i < time.size(); ++i) moment[i] = cm[i] + 1e-3 * time[i] / period;
  h.set_column("CM", moment);
  const Derivatives drifting = extract_derivatives(h, m);
  CHECK_FALSE(drifting.periodic);
}
