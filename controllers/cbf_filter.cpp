#include "controllers/cbf_filter.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "math/dense_qp.h"

namespace testbed::controllers {
namespace {

// The filter keeps nothing between steps.
struct NoState final : ControllerState {};

// A slack at or below this (m/s²) is the QP's rounding, not a relaxed row: reported as 0.
constexpr double kSlackRounding = 1e-9;

// The rows on one input alone, lo ≤ u_i ≤ hi: the hard bound and the limit row of degree
// one (u_i ≤ k·(max − x) and u_i ≥ −k·(max + x)) clamped into it, so that the two never
// contradict the hard bound (a state beyond its limit gets the bound that brings it back).
struct InputInterval {
  double bound = 0.0;                  // |u_i| ≤ bound
  double limit_lo = 0.0, limit_hi = 0.0;  // the limit row's interval, inside ±bound
};

InputInterval IntervalOf(double bound, double max_state, double state, double gain) {
  InputInterval in;
  in.bound = bound;
  in.limit_hi = std::clamp(gain * (max_state - state), -bound, bound);
  in.limit_lo = std::clamp(-gain * (max_state + state), -bound, bound);
  return in;
}

struct Rows {
  std::array<InputInterval, 2> inputs;  // a, ω
  // The nearest obstacles' rows, sorted by h; one spare place for the insertion.
  std::array<BarrierRow, CbfFilter::kMaxObstacleRows + 1> obstacles;
  int obstacle_count = 0;
  double min_barrier = std::numeric_limits<double>::infinity();
};

bool Satisfies(const Rows& rows, const InputVector& u) {
  for (int i = 0; i < 2; ++i) {
    if (!(u[i] >= rows.inputs[i].limit_lo && u[i] <= rows.inputs[i].limit_hi)) return false;  // inside ±bound
  }
  for (int j = 0; j < rows.obstacle_count; ++j) {
    if (!(rows.obstacles[j].normal.dot(u) >= rows.obstacles[j].bound)) return false;
  }
  return true;
}

// u clamped into the intervals of the input rows (the fallback, and rounding's guard).
InputVector ClampToInputRows(const Rows& rows, InputVector u) {
  for (int i = 0; i < 2; ++i) u[i] = std::clamp(u[i], rows.inputs[i].limit_lo, rows.inputs[i].limit_hi);
  return u;
}

// Variables (a, ω) and, with slack, (δ_1 … δ_m); rows: the four hard bounds, the four
// limit rows, the m obstacle rows normal·u (+ δ_j) ≥ bound_j and, with slack, δ_j ≥ 0.
math::QpProblem BuildQp(const Rows& rows, const InputVector& u_nom, const CbfFilterConfig& c, bool slack) {
  const int m = rows.obstacle_count;
  const int n = slack ? 2 + m : 2;
  math::QpProblem qp;
  qp.H = math::QpMatrix::Zero(n, n);
  qp.g = math::QpVector::Zero(n);
  for (int i = 0; i < 2; ++i) {
    qp.H(i, i) = 2.0 * c.weights[i];
    qp.g[i] = -2.0 * c.weights[i] * u_nom[i];
  }
  for (int j = 2; j < n; ++j) qp.H(j, j) = 2.0 * c.slack_weight;  // the slacks, if any
  const int rows_total = slack ? 8 + 2 * m : 8 + m;
  qp.C = math::QpRows::Zero(rows_total, n);
  qp.d = math::QpRowVector::Zero(rows_total);
  for (int i = 0; i < 2; ++i) {
    const InputInterval& in = rows.inputs[i];
    const int r = 4 * i;
    qp.C(r, i) = 1.0, qp.d[r] = -in.bound;
    qp.C(r + 1, i) = -1.0, qp.d[r + 1] = -in.bound;
    qp.C(r + 2, i) = 1.0, qp.d[r + 2] = in.limit_lo;
    qp.C(r + 3, i) = -1.0, qp.d[r + 3] = -in.limit_hi;
  }
  for (int j = 0; j < m; ++j) {
    const BarrierRow& b = rows.obstacles[j];
    qp.C(8 + j, 0) = b.normal[0];
    qp.C(8 + j, 1) = b.normal[1];
    qp.d[8 + j] = b.bound;
    if (!slack) continue;
    qp.C(8 + j, 2 + j) = 1.0;
    qp.C(8 + m + j, 2 + j) = 1.0;
  }
  return qp;
}

}  // namespace

CbfFilter::CbfFilter(const CbfFilterConfig& config, const InputLimits& limits, double wheelbase,
                     double control_period, std::optional<config::ValidationProof> proof)
    : config_(config), limits_(limits), wheelbase_(wheelbase) {
  if (!proof) config::ThrowIfIssue("CbfFilter", ValidateSafetyFilter(config, control_period));
}

std::unique_ptr<ControllerState> CbfFilter::MakeState() const { return std::make_unique<NoState>(); }

void CbfFilter::Filter(const Observation& obs, ControlOutput* out, ControllerState* /*state*/) const {
  const auto start = std::chrono::steady_clock::now();
  const StateVector& s = obs.state;
  FilterStep& step = out->filter;
  step = FilterStep{};
  step.present = true;
  step.min_barrier = std::numeric_limits<double>::infinity();
  if (!s.allFinite()) {  // nothing to build rows from: the nominal's fallback stands, counted
    step.failed = true;
    return;
  }
  Rows rows;
  rows.inputs[kAccel] = IntervalOf(limits_.max_accel, limits_.max_speed, s[kV], config_.limit_gain);
  rows.inputs[kSteerRate] = IntervalOf(limits_.max_steer_rate, limits_.max_steer, s[kPhi], config_.limit_gain);

  const RobotDisc disc = RobotDiscOf(obs.robot);
  const DiscMotion motion = DiscMotionAt(s, wheelbase_, disc.offset);
  BarrierParameters params{0.0, config_.gains[0], config_.gains[1], config_.obstacle_accel_bound};
  int& count = rows.obstacle_count;
  for (const ObstacleObservation& ob : obs.obstacles) {
    if (!ob.centre.allFinite() || !ob.velocity.allFinite()) continue;  // the runner stops such runs first
    params.distance = disc.radius + FootprintDiscRadius(ob.footprint) + config_.margin;
    const std::optional<BarrierRow> row = ObstacleBarrierRow(motion, ob.centre, ob.velocity, params);
    const double h = row ? row->h : -params.distance;  // coincident centres: deepest overlap
    rows.min_barrier = std::min(rows.min_barrier, h);
    if (!row || row->h > config_.range) continue;
    int at = count;
    while (at > 0 && rows.obstacles[at - 1].h > row->h) {
      rows.obstacles[at] = rows.obstacles[at - 1];
      --at;
    }
    rows.obstacles[at] = *row;
    count = std::min(count + 1, kMaxObstacleRows);
  }

  step.obstacle_rows = count;
  step.min_barrier = rows.min_barrier;
  if (!out->u.allFinite()) {  // a nominal law's bug, not the filter's: hold still, counted
    step.failed = true;
    out->u = ClampToInputRows(rows, InputVector::Zero());
  } else if (!Satisfies(rows, out->u)) {
    // The slack is for rows that cannot all hold: first without it (the limit ρ → ∞ of
    // the slack QP, and only two variables), then with it when that is infeasible.
    math::QpSolution sol = math::SolveQp(BuildQp(rows, out->u, config_, false));
    if (sol.status == math::QpStatus::kInfeasible && count > 0) {
      sol = math::SolveQp(BuildQp(rows, out->u, config_, true));
    }
    const bool slack = sol.x.size() > 2;
    if (sol.status == math::QpStatus::kOptimal) {
      out->u = ClampToInputRows(rows, sol.x.head<2>());
      for (int j = 0; j < count; ++j) {
        if (sol.lambda[8 + j] > 0.0) ++step.active_obstacle_rows;
        if (slack && sol.x[2 + j] > kSlackRounding) step.max_slack = std::max(step.max_slack, sol.x[2 + j]);
      }
      for (int i = 0; i < 2; ++i) {
        if (!(sol.lambda.segment<4>(4 * i).maxCoeff() > 0.0)) continue;
        // A limit row that coincides with the bound is the bound.
        const bool at_bound = std::abs(out->u[i]) >= rows.inputs[i].bound * (1.0 - 1e-12);
        (at_bound ? step.input_bound_active : step.limit_active) = true;
      }
    } else {
      step.failed = true;
      out->u = ClampToInputRows(rows, out->u);
    }
  }
  step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace testbed::controllers
