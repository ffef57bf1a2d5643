#include "sweep/sweep_summary.h"

#include "controllers/riccati_diagnostics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/plural.h"
#include "engine/metrics.h"
#include "math/quantile.h"
#include "sweep/results_table.h"

namespace testbed::sweep {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 0.975 quantile
constexpr size_t kBestGridPoints = 5;

// The runs of one cell of the summary.
struct Tally {
  std::int64_t runs = 0;
  std::array<std::int64_t, kOutcomeCount> outcomes{};
  std::int64_t with_metrics = 0;  // not errors
  std::int64_t inadmissible = 0;
  std::int64_t with_riccati = 0;  // of those, with a law that solves Riccati equations
  std::int64_t riccati = 0;       // runs with a Riccati failure
  std::int64_t claim = 0;         // success with admissible inputs
  std::vector<double> reach, clearance;
  // Per limit (engine::Limit order): the runs that broke it and their worst |value|s.
  std::array<std::int64_t, engine::kLimitCount> broken{};
  std::array<std::vector<double>, engine::kLimitCount> worst;
  // Runs with a safety filter: those that needed the slack or had an unsolved QP, and
  // their barrier-active steps and smallest barrier values.
  std::int64_t filtered = 0, slack = 0, filter_failed = 0;
  std::vector<double> barrier_active, min_barrier;
};

// The columns the summary reads.
struct Columns {
  size_t method, outcome, reach, clearance, admissible;
  std::optional<size_t> riccati;  // a method's law solves Riccati equations
  size_t barrier_active, slack, min_barrier, filter_failures;
  std::vector<size_t> groups, grid;
  std::array<size_t, engine::kLimitCount> limit_steps{}, limit_worst{};
};

Columns ColumnsOf(const SweepManifest& m, const ResultsTable& t) {
  Columns c{t.Column("method"), t.Column("outcome"), t.Column("reach_time"), t.Column("min_clearance"),
            t.Column("admissible"), t.FindColumn(controllers::kRiccatiFailures), t.Column("filter_barrier_active_steps"),
            t.Column("filter_slack_steps"), t.Column("filter_min_barrier"), t.Column("filter_failures"), {}, {}};
  for (const std::string& g : m.groups) c.groups.push_back(t.Column(g));
  for (const std::string& g : m.grid) c.grid.push_back(t.Column(g));
  for (int i = 0; i < engine::kLimitCount; ++i) {
    const std::string name = engine::LimitName(static_cast<engine::Limit>(i));
    c.limit_steps[static_cast<size_t>(i)] = t.Column(LimitStepsColumn(name));
    c.limit_worst[static_cast<size_t>(i)] = t.Column(LimitWorstColumn(name));
  }
  return c;
}

void Add(const std::vector<std::string>& row, const Columns& c, Tally* t) {
  ++t->runs;
  const Outcome outcome = OutcomeFromName(row[c.outcome]).value_or(Outcome::kError);
  ++t->outcomes[static_cast<size_t>(outcome)];
  if (outcome == Outcome::kError) return;
  ++t->with_metrics;
  const bool admissible = row[c.admissible] == "true";
  t->inadmissible += !admissible;
  if (c.riccati && !row[*c.riccati].empty()) {
    ++t->with_riccati;
    t->riccati += CountCell(row[*c.riccati]).value_or(0) > 0;
  }
  t->claim += outcome == Outcome::kSuccess && admissible;
  for (size_t i = 0; i < c.limit_steps.size(); ++i) {
    if (CountCell(row[c.limit_steps[i]]).value_or(0) == 0) continue;
    ++t->broken[i];
    if (const auto v = FiniteCell(row[c.limit_worst[i]])) t->worst[i].push_back(*v);
  }
  if (const auto v = FiniteCell(row[c.reach])) t->reach.push_back(*v);
  if (const auto v = FiniteCell(row[c.clearance])) t->clearance.push_back(*v);
  if (row[c.slack].empty()) return;  // no safety filter
  ++t->filtered;
  t->slack += CountCell(row[c.slack]).value_or(0) > 0;
  t->filter_failed += CountCell(row[c.filter_failures]).value_or(0) > 0;
  if (const auto v = FiniteCell(row[c.barrier_active])) t->barrier_active.push_back(*v);
  if (const auto v = FiniteCell(row[c.min_barrier])) t->min_barrier.push_back(*v);
}

double Rate(std::int64_t k, std::int64_t n) { return n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0; }

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json Quantiles(std::vector<double> values, const std::vector<double>& ps, const char* prefix) {
  std::sort(values.begin(), values.end());
  Json j;
  j["count"] = values.size();
  for (double p : ps) {
    char key[16];
    std::snprintf(key, sizeof key, "%s%02d", prefix, static_cast<int>(std::lround(p * 100)));
    j[key] = NumberOrNull(math::Quantile(values, p));
  }
  return j;
}

Json TallyJson(const Tally& t) {
  Json j;
  j["runs"] = t.runs;
  const std::int64_t success = t.outcomes[static_cast<size_t>(Outcome::kSuccess)];
  j["success_rate"] = Rate(success, t.runs);
  const auto [lo, hi] = t.runs > 0 ? WilsonInterval(success, t.runs) : std::pair<double, double>{0.0, 1.0};
  j["success_interval_95"] = {lo, hi};
  Json outcomes;
  for (int k = 0; k < kOutcomeCount; ++k) outcomes[OutcomeName(static_cast<Outcome>(k))] = t.outcomes[static_cast<size_t>(k)];
  j["outcomes"] = outcomes;
  j["collision_rate"] = Rate(t.outcomes[static_cast<size_t>(Outcome::kCollision)], t.runs);
  j["claim_rate"] = Rate(t.claim, t.runs);
  j["inadmissible_rate"] = Rate(t.inadmissible, t.with_metrics);
  Json limits;
  for (int i = 0; i < engine::kLimitCount; ++i) {
    const auto k = static_cast<size_t>(i);
    std::vector<double> worst = t.worst[k];
    std::sort(worst.begin(), worst.end());
    limits[engine::LimitName(static_cast<engine::Limit>(i))] = {
        {"runs_broken", t.broken[k]},
        {"rate", Rate(t.broken[k], t.with_metrics)},
        {"worst_p50", NumberOrNull(math::Quantile(worst, 0.5))},
        {"worst_max", worst.empty() ? Json(nullptr) : Json(worst.back())}};
  }
  j["limits"] = limits;
  // Null where runs ran and none of their laws solves Riccati equations (pure pursuit, a
  // plug-in); 0 where nothing ran, as ever.
  j["riccati_failure_rate"] =
      t.with_metrics > 0 && t.with_riccati == 0 ? Json(nullptr) : Json(Rate(t.riccati, t.with_riccati));
  j["numerical_failures"] = t.outcomes[static_cast<size_t>(Outcome::kNumericalFailure)];
  j["reach_time_s"] = Quantiles(t.reach, {0.1, 0.5, 0.9}, "p");
  j["min_clearance_m"] = Quantiles(t.clearance, {0.05, 0.5, 0.95}, "p");
  if (t.filtered > 0) {
    j["safety_filter"] = {{"runs", t.filtered},
                          {"runs_with_slack", t.slack},
                          {"slack_rate", Rate(t.slack, t.filtered)},
                          {"runs_with_unsolved_qp", t.filter_failed},
                          {"barrier_active_steps", Quantiles(t.barrier_active, {0.1, 0.5, 0.9}, "p")},
                          {"min_barrier_m", Quantiles(t.min_barrier, {0.05, 0.5, 0.95}, "p")}};
  }
  return j;
}

// Per method, the grid points ranked by their claim rate, then median clearance.
Json GridJson(const SweepManifest& m, const ResultsTable& t, const Columns& c, const std::string& method) {
  std::map<std::vector<std::string>, Tally> points;
  std::vector<std::vector<std::string>> order;  // first appearance = grid order
  for (const auto& row : t.rows) {
    if (row[c.method] != method) continue;
    std::vector<std::string> key;
    for (size_t col : c.grid) key.push_back(row[col]);
    auto [it, fresh] = points.try_emplace(key);
    if (fresh) order.push_back(key);
    Add(row, c, &it->second);
  }
  std::int64_t all = 0;
  struct Ranked {
    size_t position;
    double rate, clearance;
  };
  std::vector<Ranked> ranked;
  for (size_t k = 0; k < order.size(); ++k) {
    Tally& tally = points.at(order[k]);
    all += tally.claim == tally.runs;
    std::sort(tally.clearance.begin(), tally.clearance.end());
    const double median = math::Quantile(tally.clearance, 0.5);
    ranked.push_back({k, Rate(tally.claim, tally.runs), std::isnan(median) ? -INFINITY : median});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    return a.rate != b.rate ? a.rate > b.rate : a.clearance > b.clearance;
  });
  Json j;
  j["grid_points"] = order.size();
  j["grid_points_meeting_claim"] = all;
  j["fraction_meeting_claim"] = Rate(all, static_cast<std::int64_t>(order.size()));
  Json best = Json::array();
  for (size_t k = 0; k < std::min(kBestGridPoints, ranked.size()); ++k) {
    Json point;
    Json values;
    for (size_t a = 0; a < m.grid.size(); ++a) values[m.grid[a]] = order[ranked[k].position][a];
    point["values"] = values;
    const Tally& tally = points.at(order[ranked[k].position]);
    point["claim_rate"] = ranked[k].rate;
    point["runs"] = tally.runs;
    point["min_clearance_median_m"] = NumberOrNull(ranked[k].clearance);
    best.push_back(point);
  }
  j["best"] = best;
  return j;
}

}  // namespace

std::pair<double, double> WilsonInterval(std::int64_t successes, std::int64_t n) {
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = kZ95 / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  // At k = 0 and k = n the bounds are exactly 0 and 1; rounding would leave 1e-17 off.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

Json Summarize(const SweepManifest& m, const ResultsTable& t) {
  const Columns c = ColumnsOf(m, t);
  Json j;
  j["sweep"] = m.name;
  j["sweep_hash"] = m.sweep_hash;
  j["base_scene_hash"] = m.base_hash;
  j["runs"] = t.rows.size();
  j["runs_expected"] = m.runs;
  j["interval"] = "95% Wilson score";
  j["quantiles"] = "linear interpolation (type 7)";
  Tally all;
  std::map<std::string, Tally> by_method;
  std::map<std::pair<std::string, std::vector<std::string>>, Tally> by_group;
  std::vector<std::vector<std::string>> group_order;
  for (const auto& row : t.rows) {
    Add(row, c, &all);
    Add(row, c, &by_method[row[c.method]]);
    std::vector<std::string> values;
    for (size_t col : c.groups) values.push_back(row[col]);
    if (std::find(group_order.begin(), group_order.end(), values) == group_order.end()) group_order.push_back(values);
    Add(row, c, &by_group[{row[c.method], values}]);
  }
  j["all"] = TallyJson(all);
  Json methods = Json::array();
  for (const std::string& method : m.methods) {
    Json e;
    e["method"] = method;
    const auto it = by_method.find(method);
    e.update(TallyJson(it != by_method.end() ? it->second : Tally{}));
    if (!m.grid.empty()) e["grid"] = GridJson(m, t, c, method);
    methods.push_back(e);
  }
  j["methods"] = methods;
  if (!m.groups.empty()) {
    Json groups = Json::array();
    for (const std::string& method : m.methods) {
      for (const auto& values : group_order) {
        const auto it = by_group.find({method, values});
        if (it == by_group.end()) continue;
        Json e;
        e["method"] = method;
        Json g;
        for (size_t k = 0; k < m.groups.size(); ++k) g[m.groups[k]] = values[k];
        e["groups"] = g;
        e.update(TallyJson(it->second));
        groups.push_back(e);
      }
    }
    j["by_group"] = groups;
  }
  return j;
}

namespace {

// "METHOD: limits broken: a in 100.0% of runs (worst p50 18.2 m/s^2, max 145 m/s^2), ..."
// for a method with an inadmissible run; empty otherwise.
std::string LimitsLine(const Json& e) {
  if (!e.contains("limits")) return "";
  std::string parts;
  for (int i = 0; i < engine::kLimitCount; ++i) {
    const auto limit = static_cast<engine::Limit>(i);
    const Json& l = e["limits"][engine::LimitName(limit)];
    if (l["runs_broken"].get<long long>() == 0) continue;
    const auto value = [unit = engine::LimitUnit(limit)](const Json& v) {
      if (!v.is_number()) return std::string("-");
      char b[48];
      std::snprintf(b, sizeof b, "%.3g %s", v.get<double>(), unit);
      return std::string(b);
    };
    char part[192];
    std::snprintf(part, sizeof part, "%s%s in %.1f%% of runs (worst p50 %s, max %s)", parts.empty() ? "" : ", ",
                  engine::LimitName(limit), 100.0 * l["rate"].get<double>(), value(l["worst_p50"]).c_str(),
                  value(l["worst_max"]).c_str());
    parts += part;
  }
  return parts.empty() ? "" : e["method"].get<std::string>() + ": limits broken: " + parts + "\n";
}

}  // namespace

std::string SummaryText(const Json& s) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %6s  %-23s %7s %7s %7s %7s %7s %9s %9s\n", "method", "runs",
                "success [95% interval]", "collide", "no-goal", "numeric", "inadm.", "riccati", "reach p50",
                "clear p50");
  out += line;
  const auto row = [&out, &line](const std::string& label, const Json& e) {
    const auto pct = [](const Json& v) { return 100.0 * v.get<double>(); };
    const auto value = [](const Json& v, const char* unit) {
      char b[32];
      if (v.is_null()) return std::string("-");
      std::snprintf(b, sizeof b, "%.3g%s", v.get<double>(), unit);
      return std::string(b);
    };
    char interval[64];
    std::snprintf(interval, sizeof interval, "%5.1f%% [%5.1f, %5.1f]", pct(e["success_rate"]),
                  pct(e["success_interval_95"][0]), pct(e["success_interval_95"][1]));
    const double runs = e["runs"].get<double>();
    char riccati[32] = "-";
    if (!e["riccati_failure_rate"].is_null()) std::snprintf(riccati, sizeof riccati, "%6.1f%%", pct(e["riccati_failure_rate"]));
    const auto share = [runs](const Json& count) { return runs > 0 ? 100.0 * count.get<double>() / runs : 0.0; };
    std::snprintf(line, sizeof line, "%-28s %6lld  %-23s %6.1f%% %6.1f%% %6.1f%% %6.1f%% %7s %9s %9s\n",
                  label.c_str(), static_cast<long long>(runs), interval, pct(e["collision_rate"]),
                  share(e["outcomes"]["not_reached"]), share(e["outcomes"]["numerical_failure"]),
                  pct(e["inadmissible_rate"]), riccati,
                  value(e["reach_time_s"]["p50"], " s").c_str(), value(e["min_clearance_m"]["p50"], " m").c_str());
    out += line;
  };
  for (const Json& e : s["methods"]) row(e["method"].get<std::string>(), e);
  if (s.contains("by_group")) {
    for (const Json& e : s["by_group"]) {
      std::string label = "  " + e["method"].get<std::string>();
      for (const auto& [key, value] : e["groups"].items()) label += " " + key + "=" + value.get<std::string>();
      row(label, e);
    }
  }
  for (const Json& e : s["methods"]) {
    if (!e.contains("grid")) continue;
    const Json& g = e["grid"];
    const long long meeting = g["grid_points_meeting_claim"].get<long long>();
    std::snprintf(line, sizeof line, "%s: %lld of %s %s the claim (success, admissible)",
                  e["method"].get<std::string>().c_str(), meeting,
                  common::Counted(g["grid_points"].get<long long>(), "grid point").c_str(),
                  meeting == 1 ? "meets" : "meet");
    out += line;
    if (!g["best"].empty()) {
      out += "; best:";
      for (const auto& [key, value] : g["best"][0]["values"].items()) out += " " + key + "=" + value.get<std::string>();
      std::snprintf(line, sizeof line, " (%.0f%% of its runs)", 100.0 * g["best"][0]["claim_rate"].get<double>());
      out += line;
    }
    out += "\n";
  }
  for (const Json& e : s["methods"]) out += LimitsLine(e);
  for (const Json& e : s["methods"]) {
    if (!e.contains("safety_filter")) continue;
    const Json& f = e["safety_filter"];
    const Json& low = f["min_barrier_m"]["p05"];
    char barrier[32] = "-";
    if (!low.is_null()) std::snprintf(barrier, sizeof barrier, "%.3g m", low.get<double>());
    std::snprintf(line, sizeof line,
                  "%s: safety filter needed its slack in %lld of %s (%.1f%%), unsolved QP in %lld; "
                  "min barrier p05 %s\n",
                  e["method"].get<std::string>().c_str(), f["runs_with_slack"].get<long long>(),
                  common::Counted(f["runs"].get<long long>(), "run").c_str(), 100.0 * f["slack_rate"].get<double>(),
                  f["runs_with_unsolved_qp"].get<long long>(), barrier);
    out += line;
  }
  return out;
}

}  // namespace testbed::sweep
