#include "sweep/results_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "common/file_text.h"
#include "common/plural.h"
#include "config/config_issue.h"

#include "controllers/riccati_diagnostics.h"
#include "outputs/law_value_text.h"
#include "outputs/number_text.h"

namespace testbed::sweep {
namespace {

constexpr const char* kOutcomeNames[kOutcomeCount] = {"error", "numerical_failure", "collision", "not_reached",
                                                      "success"};

std::string Number(double v) { return outputs::NumberText(v); }
std::string Optional(const std::optional<double>& v) { return v ? Number(*v) : ""; }
std::string Bool(bool b) { return b ? "true" : "false"; }

}  // namespace

std::string LimitStepsColumn(const std::string& limit) { return "limit_" + limit + "_steps"; }
std::string LimitWorstColumn(const std::string& limit) { return "limit_" + limit + "_worst"; }

const char* OutcomeName(Outcome outcome) { return kOutcomeNames[static_cast<int>(outcome)]; }

std::optional<Outcome> OutcomeFromName(std::string_view name) {
  for (int k = 0; k < kOutcomeCount; ++k) {
    if (name == kOutcomeNames[k]) return static_cast<Outcome>(k);
  }
  return std::nullopt;
}

Outcome OutcomeOf(const engine::RunMetrics& m) {
  if (m.numerical_failure) return Outcome::kNumericalFailure;
  if (m.collision) return Outcome::kCollision;
  if (!m.reach_time) return Outcome::kNotReached;
  return Outcome::kSuccess;
}

namespace {

// The fixed columns before and after the laws' run values.
const std::vector<MetricColumn>& FixedBefore() {
  using K = CellKind;
  static const std::vector<MetricColumn> columns = {
      {"collision", K::kBool, true},
      {"first_collision_time", K::kNumber, false},
      {"first_collision_obstacle", K::kText, false},
      {"collided_obstacles", K::kCount, true},
      {"min_clearance", K::kNumber, false},
      {"min_clearance_time", K::kNumber, false},
      {"reach_time", K::kNumber, false},
      {"settle_time", K::kNumber, false},
      {"path_length", K::kNumber, true},
      {"final_error", K::kNumber, true},
      {"max_abs_a", K::kNumber, true},
      {"max_abs_omega", K::kNumber, true},
      {"total_variation_a", K::kNumber, true},
      {"total_variation_omega", K::kNumber, true},
      {"admissible", K::kBool, true},
      {"inadmissible_control_steps", K::kCount, true}};
  return columns;
}

const std::vector<MetricColumn>& FixedAfter() {
  using K = CellKind;
  static const std::vector<MetricColumn> columns = [] {
    std::vector<MetricColumn> c = {{"control_steps", K::kCount, true},
                                   {"saturated_steps", K::kCount, true},
                                   {"max_tilt", K::kNumber, true},
                                   {"simulated_time", K::kNumber, true},
                                   {"stopped_early", K::kBool, true}};
    // Per limit (metrics.json's `limits`): the control steps that broke it and the worst
    // |value| while broken (0 if never).
    for (int i = 0; i < engine::kLimitCount; ++i) {
      const std::string name = engine::LimitName(static_cast<engine::Limit>(i));
      c.push_back({LimitStepsColumn(name), K::kCount, true});
      c.push_back({LimitWorstColumn(name), K::kNumber, true});
    }
    // The safety filter's (empty cells without one).
    c.insert(c.end(), {{"filter_barrier_active_steps", K::kCount, false},
                       {"filter_input_bound_active_steps", K::kCount, false},
                       {"filter_limit_active_steps", K::kCount, false},
                       {"filter_slack_steps", K::kCount, false},
                       {"filter_max_slack", K::kNumber, false},
                       {"filter_min_barrier", K::kNumber, false},
                       {"filter_failures", K::kCount, false}});
    return c;
  }();
  return columns;
}

// A law value as results.csv writes it: as trajectory.csv does; empty where the run's law
// has no such value.
std::string LawCell(const engine::RunMetrics& m, const std::string& name) {
  const std::optional<size_t> i = m.LawIndex(name);
  return i ? outputs::LawValueText(m.law_columns[*i], m.law_values[*i]) : "";
}

}  // namespace

std::vector<MetricColumn> MetricColumnKinds(const std::vector<std::string>& law) {
  std::vector<MetricColumn> columns = FixedBefore();
  // The laws' values are numbers; SDRE's and LQR's count read back as one, as ever.
  for (const std::string& name : law) {
    columns.push_back({name, name == controllers::kRiccatiFailures ? CellKind::kCount : CellKind::kNumber, false});
  }
  columns.insert(columns.end(), FixedAfter().begin(), FixedAfter().end());
  return columns;
}

std::vector<std::string> MetricColumns(const std::vector<std::string>& law) {
  std::vector<std::string> n;
  for (const MetricColumn& c : MetricColumnKinds(law)) n.push_back(c.name);
  return n;
}

std::vector<std::string> MetricCells(const engine::RunMetrics& m, const std::vector<std::string>& law) {
  const bool hit = !m.collisions.empty();
  const bool clearance = std::isfinite(m.min_clearance);
  std::vector<std::string> cells = {Bool(m.collision),
          hit ? Number(m.collisions.front().time) : "",
          hit ? m.collisions.front().name : "",
          std::to_string(m.collisions.size()),
          clearance ? Number(m.min_clearance) : "",
          clearance ? Number(m.min_clearance_time) : "",
          Optional(m.reach_time),
          Optional(m.settle_time),
          Number(m.path_length),
          Number(m.final_error),
          Number(m.max_abs_a),
          Number(m.max_abs_omega),
          Number(m.total_variation_a),
          Number(m.total_variation_omega),
          Bool(m.admissible),
          std::to_string(m.inadmissible_control_steps)};
  for (const std::string& name : law) cells.push_back(LawCell(m, name));
  for (const std::string& c : {std::to_string(m.control_steps), std::to_string(m.saturated_steps),
                               Number(m.max_tilt), Number(m.simulated_time), Bool(m.stopped_early)}) {
    cells.push_back(c);
  }
  for (const engine::LimitRecord& limit : m.limits) {
    cells.push_back(std::to_string(limit.control_steps));
    cells.push_back(Number(limit.worst));
  }
  const std::optional<engine::FilterMetrics>& f = m.filter;
  if (!f) {
    cells.resize(cells.size() + 7);
    return cells;
  }
  cells.push_back(std::to_string(f->barrier_active_steps));
  cells.push_back(std::to_string(f->input_bound_active_steps));
  cells.push_back(std::to_string(f->limit_active_steps));
  cells.push_back(std::to_string(f->slack_steps));
  cells.push_back(Number(f->max_slack));
  cells.push_back(std::isfinite(f->min_barrier) ? Number(f->min_barrier) : "");
  cells.push_back(std::to_string(f->failures));
  return cells;
}

std::vector<std::string> HeaderColumns(const std::vector<std::string>& varied, const std::vector<std::string>& law) {
  std::vector<std::string> h = {"index"};
  h.insert(h.end(), varied.begin(), varied.end());
  const std::vector<std::string> metrics = MetricColumns(law);
  h.insert(h.end(), metrics.begin(), metrics.end());
  h.push_back("outcome");
  h.push_back("reason");
  return h;
}

std::optional<std::vector<std::string>> LawColumnsOf(const std::vector<std::string>& header) {
  const auto before = std::find(header.begin(), header.end(), FixedBefore().back().name);
  if (before == header.end()) return std::nullopt;
  const auto after = std::find(before, header.end(), FixedAfter().front().name);
  if (after == header.end()) return std::nullopt;
  return std::vector<std::string>(before + 1, after);
}

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t k = 0; k < cells.size(); ++k) {
    if (k > 0) line += ',';
    const std::string& c = cells[k];
    if (c.find_first_of(",\"\n\r") == std::string::npos) {
      line += c;
      continue;
    }
    line += '"';
    for (char ch : c) {
      if (ch == '"') line += "\"\"";
      else line += (ch == '\n' || ch == '\r') ? ' ' : ch;
    }
    line += '"';
  }
  line += '\n';
  return line;
}

std::optional<std::vector<std::string>> ParseCsvLine(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t k = 0; k < line.size(); ++k) {
    const char ch = line[k];
    if (quoted) {
      if (ch != '"') {
        cells.back() += ch;
      } else if (k + 1 < line.size() && line[k + 1] == '"') {
        cells.back() += '"';
        ++k;
      } else {
        quoted = false;
        if (k + 1 < line.size() && line[k + 1] != ',') return std::nullopt;
      }
    } else if (ch == ',') {
      cells.emplace_back();
    } else if (ch == '"' && cells.back().empty()) {
      quoted = true;
    } else {
      cells.back() += ch;
    }
  }
  if (quoted) return std::nullopt;
  return cells;
}

std::optional<size_t> ResultsTable::FindColumn(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<size_t>(it - header.begin());
}

size_t ResultsTable::Column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    throw config::InputError("results.csv has no column '" + name + "': not the results of this sweep");
  }
  return static_cast<size_t>(it - header.begin());
}

std::vector<std::string_view> CompleteLines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t at = 0;
  for (size_t nl; (nl = text.find('\n', at)) != std::string_view::npos; at = nl + 1) {
    lines.push_back(text.substr(at, nl - at));
  }
  return lines;
}

std::optional<std::int64_t> CountCell(std::string_view cell) {
  if (cell.empty() || cell.size() > 18 || cell.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  return std::stoll(std::string(cell));
}

std::optional<double> NumberCell(std::string_view cell) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size()) return std::nullopt;
  return v;
}

std::optional<double> FiniteCell(std::string_view cell) {
  const std::optional<double> v = NumberCell(cell);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

std::optional<std::int64_t> RowIndex(std::string_view line) { return CountCell(line.substr(0, line.find(','))); }

ResultsTable ReadResults(const std::filesystem::path& path) {
  const std::optional<std::string> text = common::ReadFileText(path);
  if (!text) throw config::InputError("cannot read " + path.string());
  return ParseResults(*text, path.string());
}

ResultsTable ParseResults(std::string_view text, const std::string& label) {
  ResultsTable t;
  long number = 0;
  for (const std::string_view line : CompleteLines(text)) {
    ++number;
    std::optional<std::vector<std::string>> cells = ParseCsvLine(line);
    if (!cells || (number > 1 && cells->size() != t.header.size())) {
      throw config::InputError(label + ":" + std::to_string(number) + ": not a row of " +
                               common::Counted(static_cast<long long>(t.header.size()), "cell"));
    }
    if (number == 1) {
      t.header = std::move(*cells);
    } else {
      t.rows.push_back(std::move(*cells));
    }
  }
  return t;
}

}  // namespace testbed::sweep
