#include "outputs/expectations.h"

#include "controllers/riccati_diagnostics.h"
#include "outputs/number_text.h"

#include <sstream>

namespace testbed::outputs {

using scene::ExpectConfig;
using engine::RunMetrics;

namespace {

std::string Describe(const RunMetrics& m) {
  if (m.collisions.empty()) return "no collision";
  std::ostringstream s;
  s << "collided with '" << m.collisions.front().name << "' at t=" << m.collisions.front().time
    << " s";
  return s.str();
}

}  // namespace

std::vector<std::string> CheckExpectations(const ExpectConfig& e, const RunMetrics& m) {
  std::vector<std::string> failures;
  auto fail = [&failures](const std::ostringstream& line) { failures.push_back(line.str()); };
  // Whatever else held, a run that failed numerically proves nothing.
  if (m.numerical_failure) failures.push_back("numerical failure: " + *m.numerical_failure);
  if (e.collision && *e.collision != m.collision) {
    std::ostringstream s;
    s << "expected collision: " << (*e.collision ? "true" : "false") << ", got " << Describe(m);
    fail(s);
  }
  if (e.reach_within && (!m.reach_time || *m.reach_time > *e.reach_within)) {
    std::ostringstream s;
    s << "expected reach_within: " << *e.reach_within << " s, got ";
    if (m.reach_time) s << "reach_time " << *m.reach_time << " s";
    else s << "goal never reached (final_error " << m.final_error << " m)";
    fail(s);
  }
  if (e.min_clearance_above && !(m.min_clearance >= *e.min_clearance_above)) {
    std::ostringstream s;
    s << "expected min_clearance_above: " << *e.min_clearance_above << " m, got "
      << m.min_clearance << " m at t=" << m.min_clearance_time << " s";
    fail(s);
  }
  if (e.final_error_below && !(m.final_error <= *e.final_error_below)) {
    std::ostringstream s;
    s << "expected final_error_below: " << *e.final_error_below << " m, got " << m.final_error
      << " m";
    fail(s);
  }
  // Validation lets the key through only with a Riccati law, which declares the value.
  const double riccati_failures = m.LawValue(controllers::kRiccatiFailures).value_or(0.0);
  if (e.max_riccati_failures && riccati_failures > static_cast<double>(*e.max_riccati_failures)) {
    std::ostringstream s;
    s << "expected max_riccati_failures: " << *e.max_riccati_failures << ", got "
      << static_cast<long>(riccati_failures);
    fail(s);
  }
  if (e.admissible && *e.admissible != m.admissible) {
    std::ostringstream s;
    s << "expected admissible: " << (*e.admissible ? "true" : "false") << ", got "
      << (m.admissible ? "true" : "false") << " (" << m.inadmissible_control_steps << " of "
      << m.control_steps << " control steps outside the limits";
    for (int i = 0; i < engine::kLimitCount; ++i) {
      const engine::LimitRecord& r = m.limits[i];
      if (r.control_steps == 0) continue;
      const auto limit = static_cast<engine::Limit>(i);
      s << "; " << engine::LimitName(limit) << ": " << r.control_steps << " steps, worst " << r.worst << " "
        << engine::LimitUnit(limit) << " (limit " << r.limit
        << (r.tolerance > 0 ? " + tolerance " + NumberText(r.tolerance) : std::string()) << "), first at t="
        << r.first_time.value_or(0) << " s";
    }
    s << ")";
    fail(s);
  }
  if (e.filter_slack && m.filter && *e.filter_slack != (m.filter->slack_steps > 0)) {
    std::ostringstream s;
    s << "expected filter_slack: " << (*e.filter_slack ? "true" : "false") << ", got " << m.filter->slack_steps
      << " control steps with slack (largest " << m.filter->max_slack << " m/s^2)";
    fail(s);
  }
  if (m.filter && m.filter->failures > 0) {
    std::ostringstream s;
    s << "safety filter could not solve " << m.filter->failures << " control steps (see metrics.json)";
    fail(s);
  }
  if (m.numerical_failure) failures.push_back("run stopped: " + *m.numerical_failure);
  return failures;
}

}  // namespace testbed::outputs
