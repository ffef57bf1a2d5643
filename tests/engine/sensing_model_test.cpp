// The sensing model's promises: each injected noise has the configured mean and standard
// deviation, a latency of k control periods shifts what is shown by exactly k steps,
// obstacles out of range or view are not shown, a dropped measurement is held or
// extrapolated, and one source's draws do not depend on any other source.
#include "engine/sensing_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace testbed::engine {
namespace {

using controllers::Observation;
using controllers::StateVector;

constexpr double kPeriod = 0.01;  // control period (s)
constexpr long kSteps = 4000;     // n of the statistical checks

// The obstacles' truth: one at (3, 1) moving at (0.5, -0.2) m/s, one fixed at (−2, 0).
std::vector<Eigen::Vector2d> Centres(double t) { return {{3.0 + 0.5 * t, 1.0 - 0.2 * t}, {-2.0, 0.0}}; }
const std::vector<Eigen::Vector2d> kVelocities = {{0.5, -0.2}, {0.0, 0.0}};
const std::vector<controllers::ObstacleFootprint> kFootprints(2);
const StateVector kState(0.5, -0.25, 0.3, 1.2, 0.1);

struct Step {
  Observation obs;
  SensingSample sample;
};

// Runs the model for `steps` control steps at a fixed robot state.
std::vector<Step> Observe(const scene::SensingConfig& config, long steps, std::uint64_t seed = 7) {
  const SensingModel model(config, seed, kPeriod, 2);
  SensingState state = model.MakeState();
  std::vector<Step> out(static_cast<size_t>(steps));
  for (long j = 0; j < steps; ++j) {
    const double t = static_cast<double>(j) * kPeriod;
    model.Observe(j, t, kState, Centres(t), kVelocities, kFootprints, &state, &out[j].obs, &out[j].sample);
  }
  return out;
}

// |mean − expected| < 4σ/√n and |s/σ − 1| < 4/√(2n) for the n values.
void ExpectNormal(const std::vector<double>& values, double mean, double sigma, const std::string& what) {
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  const double m = sum / n;
  double ss = 0.0;
  for (double v : values) ss += (v - m) * (v - m);
  const double s = std::sqrt(ss / (n - 1.0));
  EXPECT_LT(std::abs(m - mean), 4.0 * sigma / std::sqrt(n)) << what << ": mean " << m;
  EXPECT_LT(std::abs(s / sigma - 1.0), 4.0 / std::sqrt(2.0 * n)) << what << ": s " << s;
}

TEST(SensingModel, ObstacleNoiseHasTheConfiguredMeanAndDeviation) {
  scene::SensingConfig c;
  c.obstacles.position_std = 0.3;
  c.obstacles.velocity_std = 0.1;
  c.obstacles.position_bias = {0.05, -0.02};
  c.obstacles.velocity_bias = {0.01, 0.0};
  const std::vector<Step> run = Observe(c, kSteps);
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> dp, dv;
    for (long j = 0; j < kSteps; ++j) {
      const double t = static_cast<double>(j) * kPeriod;
      ASSERT_EQ(run[j].obs.obstacles.size(), 2u);
      dp.push_back(run[j].obs.obstacles[0].centre[axis] - Centres(t)[0][axis]);
      dv.push_back(run[j].obs.obstacles[0].velocity[axis] - kVelocities[0][axis]);
    }
    ExpectNormal(dp, c.obstacles.position_bias[axis], 0.3, "position axis " + std::to_string(axis));
    ExpectNormal(dv, c.obstacles.velocity_bias[axis], 0.1, "velocity axis " + std::to_string(axis));
  }
}

TEST(SensingModel, StateNoiseHasTheConfiguredDeviationPerComponent) {
  scene::SensingConfig c;
  c.state.noise_std << 0.02, 0.04, 0.01, 0.05, 0.003;
  const std::vector<Step> run = Observe(c, kSteps);
  for (int k = 0; k < 5; ++k) {
    std::vector<double> e;
    for (const Step& s : run) e.push_back(s.obs.state[k] - kState[k]);
    ExpectNormal(e, 0.0, c.state.noise_std[k], "state component " + std::to_string(k));
  }
}

TEST(SensingModel, DisturbanceHasTheConfiguredMeanAndDeviationPerPhysicsStep) {
  scene::SensingConfig c;
  c.actuation.disturbance = {0.2, 0.5, -0.1, 0.05};
  const SensingModel model(c, 3, kPeriod, 0);
  std::vector<double> a, r;
  for (long k = 0; k < kSteps; ++k) {
    a.push_back(model.Disturbance(k).x());
    r.push_back(model.Disturbance(k).y());
  }
  ExpectNormal(a, 0.2, 0.5, "longitudinal");
  ExpectNormal(r, -0.1, 0.05, "yaw rate");
}

TEST(SensingModel, DropoutLosesTheConfiguredShareAndHoldsTheLastMeasurement) {
  scene::SensingConfig c;
  c.obstacles.dropout = 0.3;
  const std::vector<Step> run = Observe(c, kSteps);
  long dropped = 0;
  for (long j = 1; j < kSteps; ++j) {
    const ShownObstacle& ob = run[j].sample.obstacles[0];
    if (!run[j - 1].sample.obstacles[0].present) continue;  // never measured yet
    if (run[j].sample.taken[0] != MeasurementStatus::kDropped) {
      EXPECT_TRUE(ob.fresh);
      EXPECT_EQ(ob.age, 0.0);
      continue;
    }
    ++dropped;
    EXPECT_TRUE(ob.present);
    EXPECT_FALSE(ob.fresh);
    EXPECT_GT(ob.age, 0.0);
    EXPECT_EQ(ob.centre, run[j - 1].sample.obstacles[0].centre);  // held
  }
  const double n = kSteps - 1, p = 0.3;
  EXPECT_LT(std::abs(static_cast<double>(dropped) / n - p), 4.0 * std::sqrt(p * (1 - p) / n)) << dropped << " dropped";
}

TEST(SensingModel, ExtrapolationMovesAHeldMeasurementAtItsVelocity) {
  scene::SensingConfig c;
  c.obstacles.dropout = 0.5;
  c.obstacles.on_dropout = scene::DropoutPolicy::kExtrapolate;
  const std::vector<Step> run = Observe(c, 400);
  int checked = 0;
  for (long j = 1; j < 400; ++j) {
    const ShownObstacle& ob = run[j].sample.obstacles[0];
    if (!ob.present || ob.fresh) continue;
    const double t = static_cast<double>(j) * kPeriod;
    // No noise: extrapolating the exact motion at its exact velocity is the truth.
    EXPECT_NEAR((ob.centre - Centres(t)[0]).norm(), 0.0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(SensingModel, LatencyOfKPeriodsShiftsWhatIsShownByKSteps) {
  scene::SensingConfig now;
  now.obstacles.position_std = 0.1;
  now.state.noise_std.setConstant(0.01);
  scene::SensingConfig late = now;
  const long k = 3;
  late.obstacles.latency = k * kPeriod;
  late.state.latency = k * kPeriod;
  const std::vector<Step> a = Observe(now, 50), b = Observe(late, 50);
  for (long j = 0; j < 50; ++j) {
    const long from = std::max(j - k, 0L);
    ASSERT_EQ(b[j].obs.obstacles.size(), 2u);
    EXPECT_EQ(b[j].obs.obstacles[0].centre, a[from].obs.obstacles[0].centre) << "step " << j;
    EXPECT_EQ(b[j].obs.state, a[from].obs.state) << "step " << j;
    EXPECT_NEAR(b[j].obs.obstacles[0].age, static_cast<double>(j - from) * kPeriod, 1e-12);
  }
}

TEST(SensingModel, ASensingPeriodHoldsEachMeasurementUntilTheNext) {
  scene::SensingConfig c;
  c.obstacles.position_std = 0.1;
  c.obstacles.period = 4 * kPeriod;
  const std::vector<Step> run = Observe(c, 20);
  for (long j = 0; j < 20; ++j) {
    EXPECT_EQ(run[j].sample.taken.empty(), j % 4 != 0) << j;
    EXPECT_EQ(run[j].obs.obstacles[0].centre, run[j - j % 4].obs.obstacles[0].centre) << j;
    EXPECT_TRUE(run[j].obs.obstacles[0].seen);
  }
}

TEST(SensingModel, ObstaclesOutOfRangeOrViewAreNotInTheObservation) {
  // The robot at (0.5, −0.25) heading 0.3 rad: obstacle 0 ahead at 2.8 m, obstacle 1 behind at 2.51 m.
  scene::SensingConfig range;
  range.obstacles.range = 2.55;
  Step at_range = Observe(range, 1)[0];
  ASSERT_EQ(at_range.obs.obstacles.size(), 1u);
  EXPECT_EQ(at_range.obs.obstacles[0].centre, Eigen::Vector2d(-2.0, 0.0));
  EXPECT_EQ(at_range.sample.taken[0], MeasurementStatus::kOutOfRange);

  scene::SensingConfig view;
  view.obstacles.field_of_view = std::numbers::pi / 2;
  Step in_view = Observe(view, 1)[0];
  ASSERT_EQ(in_view.obs.obstacles.size(), 1u);
  EXPECT_EQ(in_view.obs.obstacles[0].centre, Centres(0.0)[0]);
  EXPECT_EQ(in_view.sample.taken[1], MeasurementStatus::kOutOfView);
  EXPECT_FALSE(in_view.sample.obstacles[1].present);
}

TEST(SensingModel, EachSourceDrawsTheSameWhateverTheOthersDo) {
  scene::SensingConfig position;
  position.obstacles.position_std = 0.2;
  scene::SensingConfig all = position;
  all.obstacles.velocity_std = 0.3;
  all.obstacles.dropout = 0.4;
  all.state.noise_std.setConstant(0.05);
  all.actuation.disturbance.accel_std = 1.0;
  const std::vector<Step> a = Observe(position, 300), b = Observe(all, 300);
  int fresh = 0;
  for (long j = 0; j < 300; ++j) {
    for (size_t i = 0; i < 2; ++i) {
      if (b[j].sample.taken[i] != MeasurementStatus::kMeasured) continue;
      ++fresh;
      EXPECT_EQ(b[j].sample.obstacles[i].centre, a[j].sample.obstacles[i].centre) << j;
    }
  }
  EXPECT_GT(fresh, 250);
  // And the state noise does not depend on the obstacle sources either.
  scene::SensingConfig state_only;
  state_only.state.noise_std.setConstant(0.05);
  const std::vector<Step> c = Observe(state_only, 300);
  for (long j = 0; j < 300; ++j) EXPECT_EQ(c[j].obs.state, b[j].obs.state) << j;
}

TEST(SensingModel, AnotherSeedGivesOtherDraws) {
  scene::SensingConfig c;
  c.obstacles.position_std = 0.2;
  EXPECT_EQ(Observe(c, 5, 1)[4].obs.obstacles[0].centre, Observe(c, 5, 1)[4].obs.obstacles[0].centre);
  EXPECT_NE(Observe(c, 5, 1)[4].obs.obstacles[0].centre, Observe(c, 5, 2)[4].obs.obstacles[0].centre);
}

TEST(SensingModel, InputDelayOfKPeriodsHandsOnTheCommandKStepsLater) {
  scene::SensingConfig c;
  c.actuation.input_delay = 2 * kPeriod;
  const SensingModel model(c, 0, kPeriod, 0);
  SensingState state = model.MakeState();
  for (int j = 0; j < 6; ++j) {
    const controllers::InputVector u = model.Delay(controllers::InputVector(j + 1.0, -j - 1.0), &state);
    if (j < 2) {
      EXPECT_EQ(u, controllers::InputVector::Zero()) << j;
    } else {
      EXPECT_EQ(u, controllers::InputVector(j - 1.0, 1.0 - j)) << j;
    }
  }
}

}  // namespace
}  // namespace testbed::engine
