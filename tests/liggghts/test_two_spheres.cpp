// Two-sphere decks (tests/decks/two_spheres.in) run through the same library and style
// registration as liggghts-fj, against the closed forms of docs/cohesion_flatjoint.md.
// Tolerance: fix move sets x = x0 + v t exactly and forces come from the total opening, so
// normal, bending and twist agree to round-off (1e-9 relative); the shear case also turns the
// line of centres by du/d = 2.5e-6 rad, a second-order effect far below 1e-6.
#include <catch2/catch.hpp>

#include <cmath>

#include "flatjoint.h"
#include "sim.h"

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3, kEmod = 78e9, kDt = 1e-8;
constexpr int kSteps = 50;
const double kn = kEmod / (2 * R), A = kPi * R * R, I = kPi * std::pow(R, 4) / 4;

struct Held {  // force and torque on the held sphere at the origin ("a")
  double f[3], t[3];
};

Held run_two(const std::vector<std::string>& vars, int first = 1) {
  std::vector<std::string> v = vars;
  v.push_back("first index " + std::to_string(first));
  Sim s(v);
  s.deck("two_spheres.in");
  const int a = first == 1 ? 1 : 2;
  Held h;
  for (int c = 0; c < 3; ++c) {
    h.f[c] = s.f(a, c);
    h.t[c] = s.torque(a, c);
  }
  return h;
}
}  // namespace

TEST_CASE("two spheres: normal force k_n A du", "[deck]") {
  const Held h = run_two({"motion index 1", "vx index 0.01"});
  const double du = 0.01 * kSteps * kDt;
  CHECK(h.f[0] == Approx(kn * A * du).epsilon(1e-9));
  CHECK(std::fabs(h.f[1]) + std::fabs(h.f[2]) < 1e-12 * h.f[0]);
}

TEST_CASE("two spheres: shear force k_s A du", "[deck]") {
  const double kratio = 2.0;
  const Held h = run_two({"motion index 1", "vz index 0.01"});
  const double du = 0.01 * kSteps * kDt;
  CHECK(h.f[2] == Approx(kn / kratio * A * du).epsilon(1e-6));
}

TEST_CASE("two spheres: bending moment k_n (pi R^4/4) theta", "[deck]") {
  const double omega = 2.0, period = 2 * kPi / omega, theta = omega * kSteps * kDt;
  const Held h = run_two({"motion index 2", "wy index 1", "period index " + exact(period)});
  const double ks = kn / 2.0;
  // torque on the held sphere: bending k_n I theta less the lever of the shear force
  // k_s A (R theta) at the interface centre, R from each centre: theta (k_n I - R^2 k_s A)
  CHECK(h.t[1] == Approx(theta * (kn * I - R * R * ks * A)).epsilon(1e-6));
  CHECK(h.f[2] == Approx(ks * A * R * theta).epsilon(1e-6));
}

TEST_CASE("two spheres: twisting moment of the element layout", "[deck]") {
  const double omega = 2.0, period = 2 * kPi / omega, theta = omega * kSteps * kDt;
  const Held h = run_two({"motion index 2", "wx index 1", "period index " + exact(period)});
  const double ks = kn / 2.0;
  const double lumped = fj::Layout(2, 8).lumped_polar_moment();
  CHECK(h.t[0] == Approx(ks * std::pow(R, 4) * lumped * theta).epsilon(1e-6));
}

TEST_CASE("two spheres: swapping atom order (tags) gives the same physics", "[deck][invariance]") {
  const std::vector<std::string> motion = {"motion index 1", "vx index 0.004", "vy index -0.003",
                                           "vz index 0.007"};
  const Held h1 = run_two(motion, 1), h2 = run_two(motion, 2);
  for (int c = 0; c < 3; ++c) {
    CHECK(h2.f[c] == Approx(h1.f[c]).epsilon(1e-10).margin(1e-12));
    CHECK(h2.t[c] == Approx(h1.t[c]).epsilon(1e-10).margin(1e-15));
  }
}

TEST_CASE("two spheres: pure tension fails all 16 elements together at F = t A", "[deck][failure]") {
  // t = 6 MPa is reached at du = t/k_n = 1.538e-7 m: step 31 at 1e-8 s x 0.5 m/s
  Sim s({"motion index 1", "vx index 0.5", "steps index 40"});
  s.deck("two_spheres.in");
  CHECK(s.equal("c_fjc[6]") == 16);  // element failures in tension
  CHECK(s.equal("c_fjc[5]") == 1);   // one fully broken bond
  CHECK(s.f(1, 0) == 0.0);
}

TEST_CASE("two spheres: a large rigid rotation of the loaded pair changes no force", "[deck][invariance]") {
  Sim s({"motion index 1", "vx index 0.004", "vy index -0.003", "vz index 0.007"});
  s.deck("two_spheres.in");
  double before[3];
  for (int c = 0; c < 3; ++c) before[c] = s.f(2, c);
  // rotate both spheres rigidly by 1.5 rad about (1,2,2)/3 through the pair's middle
  s.cmd("unfix mv");
  const double angle = 1.5, steps = 20000, period = 2 * kPi * steps * kDt / angle;
  s.cmd("fix rot all move rotate 0.001 0 0 1 2 2 " + exact(period) + " units box");
  s.cmd("run 20000");
  const fj::Vec3 axis = fj::Vec3(1, 2, 2).normalized();
  const fj::Vec3 expected = Eigen::AngleAxisd(angle, axis) * fj::Vec3(before[0], before[1], before[2]);
  const fj::Vec3 after(s.f(2, 0), s.f(2, 1), s.f(2, 2));
  CHECK((after - expected).norm() < 1e-8 * expected.norm());  // measured 7e-11
}

TEST_CASE("two spheres across a periodic boundary: same closed forms", "[deck][periodic]") {
  const std::vector<std::string> motion = {"motion index 1", "vx index 0.01", "vz index 0.004", "periodic index 1"};
  const Held p = run_two(motion);
  const Held f = run_two({"motion index 1", "vx index 0.01", "vz index 0.004"});
  const double du = 0.01 * kSteps * kDt;
  CHECK(p.f[0] == Approx(kn * A * du).epsilon(1e-6));
  for (int c = 0; c < 3; ++c) {
    CHECK(p.f[c] == Approx(f.f[c]).epsilon(1e-6).margin(1e-12));
    CHECK(p.t[c] == Approx(f.t[c]).epsilon(1e-6).margin(1e-15));
  }
}

TEST_CASE("every registered model combination runs the same bond", "[deck][models]") {
  const double du = 0.01 * kSteps * kDt;
  for (const char* model : {"hertz", "hooke", "hertz/stiffness", "hooke/stiffness"})
    for (const char* tangential : {"history", "no_history"})
      for (int rolling = 0; rolling <= 4; ++rolling) {
        const Held h = run_two({"motion index 1", "vx index 0.01", std::string("model index ") + model,
                                std::string("tangential index ") + tangential,
                                "rolling index " + std::to_string(rolling)});
        INFO(model << " " << tangential << " rolling " << rolling);
        CHECK(h.f[0] == Approx(kn * A * du).epsilon(1e-9));
      }
}
