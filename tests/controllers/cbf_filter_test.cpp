// What the CBF filter promises, in closed loop on the exact bicycle model (RK4 at 1 ms,
// the filter every 10 ms with a zero-order hold): barrier invariance up to the hold's
// derived bound (docs/cbf.md), braking before a fixed obstacle, a crossing obstacle
// avoided, a robot moving away left alone bit for bit, an unavoidable case reported by
// its slack, and admissible inputs and states throughout.
#include "controllers/cbf_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace testbed::controllers {
namespace {

constexpr double kL = 0.5;
constexpr double kDt = 0.001;
constexpr int kPerControl = 10;
constexpr double kT = kDt * kPerControl;

struct MovingObstacle {
  std::function<Eigen::Vector2d(double)> centre;    // m
  std::function<Eigen::Vector2d(double)> velocity;  // m/s
  double radius = 0.25;                             // m
};

MovingObstacle Fixed(Eigen::Vector2d c) {
  return {[c](double) { return c; }, [](double) { return Eigen::Vector2d::Zero(); }};
}

MovingObstacle Moving(Eigen::Vector2d c0, Eigen::Vector2d v) {
  return {[c0, v](double t) { return Eigen::Vector2d(c0 + t * v); }, [v](double) { return v; }};
}

struct Closed {
  double min_gap = std::numeric_limits<double>::infinity();  // true h over physics steps (m)
  double max_psi2_rate = 0.0;    // J: max |dψ2/dt| during holds (m/s³)
  double max_slack = 0.0;        // m/s²
  int slack_steps = 0;
  int active_steps = 0;
  bool changed = false;          // u ≠ u_nom at some step
  bool admissible = true;        // |a|, |ω|, |v|, |φ| within the limits
  StateVector final_state = StateVector::Zero();
};

StateVector Rk4(const StateVector& s, const InputVector& u) {
  const StateVector k1 = BicycleDynamics(s, u, kL);
  const StateVector k2 = BicycleDynamics(s + 0.5 * kDt * k1, u, kL);
  const StateVector k3 = BicycleDynamics(s + 0.5 * kDt * k2, u, kL);
  const StateVector k4 = BicycleDynamics(s + kDt * k3, u, kL);
  return s + kDt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// ψ2 of every obstacle at (s, t) under the held u, with the filter's parameters and ā = 0,
// and the smallest true gap.
struct Barriers {
  double min_gap = std::numeric_limits<double>::infinity();
  std::vector<double> psi2;
};

Barriers Evaluate(const StateVector& s, double t, const InputVector& u, const std::vector<MovingObstacle>& obstacles,
                  const CbfFilterConfig& c) {
  const RobotDisc disc = RobotDiscOf(RobotGeometry{});
  const DiscMotion m = DiscMotionAt(s, kL, disc.offset);
  Barriers b;
  for (const MovingObstacle& o : obstacles) {
    const BarrierParameters p{disc.radius + o.radius + c.margin, c.gains[0], c.gains[1], 0.0};
    b.min_gap = std::min(b.min_gap, (m.p - o.centre(t)).norm() - p.distance);
    const std::optional<BarrierRow> row = ObstacleBarrierRow(m, o.centre(t), o.velocity(t), p);
    b.psi2.push_back(row ? row->normal.dot(u) - row->bound : 0.0);
  }
  return b;
}

Closed Simulate(StateVector s, const std::function<InputVector(const StateVector&)>& nominal,
           const std::vector<MovingObstacle>& obstacles, const CbfFilterConfig& c, const InputLimits& limits,
           double duration) {
  const CbfFilter filter(c, limits, kL, kT);
  const auto state = filter.MakeState();
  Closed r;
  Observation obs;
  obs.obstacles.resize(obstacles.size());
  InputVector u = InputVector::Zero();
  std::vector<double> last_psi2;
  const long steps = std::lround(duration / kDt);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * kDt;
    if (k % kPerControl == 0) {
      obs.time = t;
      obs.state = s;
      for (size_t i = 0; i < obstacles.size(); ++i) {
        obs.obstacles[i].centre = obstacles[i].centre(t);
        obs.obstacles[i].velocity = obstacles[i].velocity(t);
        obs.obstacles[i].footprint.radius = obstacles[i].radius;
      }
      ControlOutput out;
      out.u = nominal(s);
      const InputVector u_nom = out.u;
      filter.Filter(obs, &out, state.get());
      r.changed = r.changed || !(out.u.array() == u_nom.array()).all();
      r.max_slack = std::max(r.max_slack, out.filter.max_slack);
      r.slack_steps += out.filter.max_slack > 0;
      r.active_steps += out.filter.active_obstacle_rows > 0;
      u = out.u;
      last_psi2.clear();
    }
    r.admissible = r.admissible && std::abs(u[0]) <= limits.max_accel && std::abs(u[1]) <= limits.max_steer_rate &&
                   std::abs(s[kV]) <= limits.max_speed + 1e-12 && std::abs(s[kPhi]) <= limits.max_steer + 1e-12;
    const Barriers b = Evaluate(s, t, u, obstacles, c);
    r.min_gap = std::min(r.min_gap, b.min_gap);
    for (size_t i = 0; i < last_psi2.size(); ++i) {
      r.max_psi2_rate = std::max(r.max_psi2_rate, std::abs(b.psi2[i] - last_psi2[i]) / kDt);
    }
    last_psi2 = b.psi2;
    s = Rk4(s, u);
  }
  r.final_state = s;
  return r;
}

StateVector At(double x, double y, double theta, double v) {
  StateVector s;
  s << x, y, theta, v, 0.0;
  return s;
}

InputVector FullThrottle(const StateVector&) { return {5.0, 0.0}; }

TEST(CbfFilter, KeepsTheBarrierUpToTheHoldBound) {
  CbfFilterConfig c;
  c.obstacle_accel_bound = 0.0;  // exact for these obstacles, so the robot may come close
  struct Case {
    const char* what;
    StateVector start;
    MovingObstacle obstacle;
  };
  const Case cases[] = {{"head-on", At(0, 0, 0, 1.0), Fixed({4, 0})},
                        {"offset", At(0, 0, 0, 1.0), Fixed({4, 0.3})},
                        {"crossing", At(0, 0, 0, 1.5), Moving({3, -2}, {0, 1})}};
  for (const Case& k : cases) {
    const Closed r = Simulate(k.start, FullThrottle, {k.obstacle}, c, InputLimits{}, 8.0);
    ASSERT_EQ(r.slack_steps, 0) << k.what;  // feasible every step
    EXPECT_GT(r.active_steps, 0) << k.what;
    // docs/cbf.md: h ≥ −(δ_max + J·T)/(k1·k2) with J = sup |ψ̇2| over the holds.
    const double bound = (r.max_slack + r.max_psi2_rate * kT) / (c.gains[0] * c.gains[1]);
    EXPECT_GE(r.min_gap, -bound) << k.what << ": J = " << r.max_psi2_rate;
    EXPECT_TRUE(r.admissible) << k.what;
    if (std::string(k.what) == "head-on") {
      EXPECT_LT(r.min_gap, 0.05);  // it did come close
    }
  }
}

TEST(CbfFilter, KeepsItsDistanceFromTheAccelerationBoundAtRest) {
  // At rest before a fixed obstacle ψ2 ≥ 0 reads k1·k2·h ≥ ā: the robot stops there.
  const CbfFilterConfig c;
  const Closed r = Simulate(At(0, 0, 0, 1.0), FullThrottle, {Fixed({4, 0})}, c, InputLimits{}, 10.0);
  EXPECT_NEAR(r.min_gap, c.obstacle_accel_bound / (c.gains[0] * c.gains[1]), 0.01);
}

TEST(CbfFilter, StopsOrTurnsBeforeAFixedObstacleAhead) {
  const Closed r = Simulate(At(0, 0, 0, 2.0), FullThrottle, {Fixed({3, 0})}, CbfFilterConfig{}, InputLimits{}, 8.0);
  EXPECT_GT(r.min_gap, -1e-3);
  EXPECT_LT(std::abs(r.final_state[kV]), 0.05);  // it stopped: head-on, braking is all a row can ask
  EXPECT_LT(r.final_state[kX], 3.0 - 0.25);
  EXPECT_TRUE(r.admissible);
}

TEST(CbfFilter, AvoidsACrossingObstacle) {
  // The obstacle crosses the robot's line at x = 3 when the unfiltered robot would be there.
  const Closed r = Simulate(At(0, 0, 0, 1.5), [](const StateVector&) { return InputVector(0, 0); },
                       {Moving({3, -2}, {0, 1})}, CbfFilterConfig{}, InputLimits{}, 6.0);
  EXPECT_TRUE(r.changed);
  EXPECT_GT(r.min_gap, -1e-3);
  EXPECT_EQ(r.slack_steps, 0);
  EXPECT_TRUE(r.admissible);
}

TEST(CbfFilter, LeavesARobotMovingAwayAlone) {
  // Heading away from an obstacle just behind it, with a gentle nominal input.
  const Closed r = Simulate(At(0, 0, 0, 1.0), [](const StateVector&) { return InputVector(0.5, 0.1); },
                       {Fixed({-1.2, 0})}, CbfFilterConfig{}, InputLimits{}, 1.0);
  EXPECT_FALSE(r.changed);  // bit-identical every step
  EXPECT_EQ(r.active_steps, 0);
}

TEST(CbfFilter, ReportsTheSlackWhenAvoidingIsImpossible) {
  // An obstacle from behind at 2 m/s; the robot may not exceed 1 m/s.
  InputLimits limits;
  limits.max_speed = 1.0;
  const Closed r = Simulate(At(0, 0, 0, 1.0), [](const StateVector&) { return InputVector(0, 0); },
                       {Moving({-3, 0}, {2, 0})}, CbfFilterConfig{}, limits, 4.0);
  EXPECT_GT(r.slack_steps, 0);
  EXPECT_GT(r.max_slack, 0.1);
  EXPECT_LT(r.min_gap, 0.0);  // it was hit, and said why
  EXPECT_TRUE(r.admissible);  // the input bounds stayed hard
}

TEST(CbfFilter, WithoutObstaclesEnforcesOnlyTheLimits) {
  const CbfFilter filter(CbfFilterConfig{}, InputLimits{}, kL, kT);
  Observation obs;
  obs.state = At(0, 0, 0, 2.95);
  ControlOutput out;
  out.u = {40.0, -9.0};
  filter.Filter(obs, &out, filter.MakeState().get());
  EXPECT_LE(out.u[0], 10.0 * (3.0 - 2.95) + 1e-12);  // the speed row: a ≤ k·(v_max − v)
  EXPECT_EQ(out.u[1], -5.0);                         // the hard bound on ω
  EXPECT_TRUE(out.filter.present);
  EXPECT_EQ(out.filter.obstacle_rows, 0);
  EXPECT_TRUE(std::isinf(out.filter.min_barrier));
}

TEST(CbfFilter, KeepsOnlyObstaclesWithinRange) {
  CbfFilterConfig c;
  c.range = 1.0;
  const CbfFilter filter(c, InputLimits{}, kL, kT);
  Observation obs;
  obs.state = At(0, 0, 0, 1.0);
  obs.obstacles.resize(2);
  obs.obstacles[0].centre = {1.8, 0};   // gap ≈ 1.8 − 0.25 − 0.42 − 0.25 − 0.05 < 1
  obs.obstacles[1].centre = {-5, 0};
  ControlOutput out;
  filter.Filter(obs, &out, filter.MakeState().get());
  EXPECT_EQ(out.filter.obstacle_rows, 1);
  EXPECT_LT(out.filter.min_barrier, 1.0);
}

TEST(CbfFilter, ANonFiniteStateLeavesTheFallbackAndIsCounted) {
  const CbfFilter filter(CbfFilterConfig{}, InputLimits{}, kL, kT);
  Observation obs;
  obs.state = At(0, 0, 0, 1.0);
  obs.state[kV] = std::numeric_limits<double>::quiet_NaN();
  ControlOutput out;  // the nominal's fallback: u = 0
  filter.Filter(obs, &out, filter.MakeState().get());
  EXPECT_TRUE(out.filter.failed);
  EXPECT_EQ(out.u, InputVector::Zero());
}

TEST(CbfFilter, KeepsTheNearestRowsWhenManyObstaclesAreInRange) {
  const CbfFilter filter(CbfFilterConfig{}, InputLimits{}, kL, kT);
  Observation obs;
  obs.state = At(0, 0, 0, 1.5);
  // 20 obstacles on a ring ahead, 1.2 .. 3.1 m from the robot's disc centre, shuffled.
  for (int k : {7, 0, 19, 3, 12, 5, 16, 1, 9, 14, 2, 18, 6, 11, 4, 17, 8, 13, 10, 15}) {
    ObstacleObservation o;
    const double d = 1.2 + 0.1 * k, angle = 0.15 * k - 1.4;
    o.centre = Eigen::Vector2d(0.25, 0) + d * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    obs.obstacles.push_back(o);
  }
  ControlOutput out;
  out.u = {5.0, 0.0};
  filter.Filter(obs, &out, filter.MakeState().get());
  EXPECT_EQ(out.filter.obstacle_rows, CbfFilter::kMaxObstacleRows);
  const double nearest = 1.2 - (RobotDiscOf(RobotGeometry{}).radius + 0.25 + 0.05);
  EXPECT_NEAR(out.filter.min_barrier, nearest, 1e-12);
  EXPECT_FALSE(out.filter.failed);
  // The same step with only the 14 nearest gives the same input: the farthest 6 did not count.
  Observation near = obs;
  near.obstacles.clear();
  for (const ObstacleObservation& o : obs.obstacles) {
    if ((o.centre - Eigen::Vector2d(0.25, 0)).norm() < 1.2 + 0.1 * 13.5) near.obstacles.push_back(o);
  }
  ASSERT_EQ(near.obstacles.size(), 14u);
  ControlOutput again;
  again.u = {5.0, 0.0};
  filter.Filter(near, &again, filter.MakeState().get());
  EXPECT_EQ(again.u, out.u);
}

TEST(CbfFilter, ANonFiniteNominalInputIsReplacedAndCounted) {
  const CbfFilter filter(CbfFilterConfig{}, InputLimits{}, kL, kT);
  Observation obs;
  obs.state = At(0, 0, 0, 1.0);
  ControlOutput out;
  out.u = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  filter.Filter(obs, &out, filter.MakeState().get());
  EXPECT_TRUE(out.filter.failed);
  EXPECT_TRUE(out.u.allFinite());
}

TEST(CbfFilter, RejectsWhatValidateSafetyFilterRejects) {
  CbfFilterConfig c;
  c.gains = {-1.0, 2.0};
  EXPECT_THROW(CbfFilter(c, InputLimits{}, kL, kT), config::ConfigError);
  c = CbfFilterConfig{};
  c.limit_gain = 200;  // · 0.01 s > 1
  try {
    CbfFilter(c, InputLimits{}, kL, kT);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "limit_gain");
    EXPECT_NE(std::string(e.what()).find("choose limit_gain <= 100 1/s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::controllers
