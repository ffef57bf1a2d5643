#include "sweep/results_check.h"

#include <algorithm>
#include <optional>
#include <string_view>

#include "common/file_text.h"
#include "common/plural.h"
#include "config/config_issue.h"
#include "engine/metrics.h"
#include "sweep/results_table.h"
#include "sweep/sweep_runner.h"

namespace testbed::sweep {
namespace {

[[noreturn]] void Refuse(const std::string& label, size_t line, const std::string& message) {
  throw config::InputError(label + ":" + std::to_string(line) + ": " + message +
                           " (not the results of this sweep as the testbed writes them)");
}

bool Holds(CellKind kind, std::string_view cell) {
  switch (kind) {
    case CellKind::kBool: return cell == "true" || cell == "false";
    case CellKind::kCount: return CountCell(cell).has_value();
    case CellKind::kNumber: return NumberCell(cell).has_value();
    case CellKind::kText: return true;
  }
  return false;
}

const char* KindName(CellKind kind) {
  switch (kind) {
    case CellKind::kBool: return "true or false";
    case CellKind::kCount: return "a whole number";
    case CellKind::kNumber: return "a number";
    case CellKind::kText: return "text";
  }
  return "";
}

std::string Cell(std::string_view cell) { return config::Quoted(cell); }

// One row: index, the varied cells, the metrics (all empty for an error), outcome, reason.
void CheckRow(const std::vector<std::string>& row, std::int64_t index, const SweepManifest& m,
              const std::vector<MetricColumn>& kinds, const std::string& label, size_t line) {
  if (row[0] != std::to_string(index)) {
    Refuse(label, line, "index " + Cell(row[0]) + " where the shard's row of run " + std::to_string(index) + " belongs");
  }
  const size_t varied = 1, metrics = varied + m.columns.size(), outcome_at = metrics + kinds.size();
  for (size_t k = 0; k < m.columns.size(); ++k) {
    const std::string& name = m.columns[k];
    const std::string& cell = row[varied + k];
    if (name == "method" && std::find(m.methods.begin(), m.methods.end(), cell) == m.methods.end()) {
      Refuse(label, line, "column 'method': " + Cell(cell) + " is none of the sweep's methods");
    }
    if (name == "sample" && !CountCell(cell)) Refuse(label, line, "column 'sample': " + Cell(cell) + " is not a whole number");
  }
  const std::optional<Outcome> outcome = OutcomeFromName(row[outcome_at]);
  if (!outcome) Refuse(label, line, "column 'outcome': " + Cell(row[outcome_at]) + " is not an outcome");
  for (size_t k = 0; k < kinds.size(); ++k) {
    const MetricColumn& c = kinds[k];
    const std::string& cell = row[metrics + k];
    if (*outcome == Outcome::kError) {
      if (!cell.empty()) Refuse(label, line, "column '" + c.name + "': a run that could not run has no metrics");
      continue;
    }
    if (cell.empty() && c.always) Refuse(label, line, "column '" + c.name + "' is empty");
    if (!cell.empty() && !Holds(c.kind, cell)) {
      Refuse(label, line, "column '" + c.name + "': " + Cell(cell) + " is not " + KindName(c.kind));
    }
  }
}

// Why a header is not the expected one: its first column that differs; the per-limit
// columns came with testbed 0.1's admissibility report, so a file without them is older.
std::string HeaderMismatch(const std::vector<std::string>& found, const std::vector<std::string>& expected) {
  if (found.empty()) return "no header";
  size_t k = 0;
  while (k < found.size() && k < expected.size() && found[k] == expected[k]) ++k;
  std::string why = k < expected.size()
                        ? "column " + std::to_string(k + 1) + " is " + (k < found.size() ? Cell(found[k]) : "missing") +
                              " where this sweep's results have " + Cell(expected[k])
                        : "column " + std::to_string(k + 1) + " " + Cell(found[k]) + " is not one of this sweep's";
  const std::string limit = LimitStepsColumn(engine::LimitName(engine::Limit::kAccel));
  if (std::find(found.begin(), found.end(), limit) == found.end() &&
      std::find(expected.begin(), expected.end(), limit) != expected.end()) {
    why += " (no per-limit columns: written by an older testbed; run the sweep again into a new --out)";
  }
  return "another header than this sweep's: " + why;
}

}  // namespace

ResultsTable CheckResults(ResultsTable t, const SweepManifest& m, const std::string& label) {
  // The laws' columns are the methods' (not in sweep.json): read from the header, checked
  // for their form, and the rest of the header must be the sweep's around them.
  const std::vector<std::string> law = LawColumnsOf(t.header).value_or(std::vector<std::string>{});
  for (const std::string& name : law) {
    const bool named = !name.empty() && name.size() <= 80 && std::all_of(name.begin(), name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    });
    if (!named || std::count(t.header.begin(), t.header.end(), name) > 1) {
      Refuse(label, 1, "the law column " + Cell(name) + " is not a run value's name, or repeats");
    }
  }
  const std::vector<std::string> header = HeaderColumns(m.columns, law);
  if (t.header != header) Refuse(label, 1, HeaderMismatch(t.header, header));
  const std::vector<MetricColumn> kinds = MetricColumnKinds(law);
  const auto rows = static_cast<std::int64_t>(t.rows.size());
  if (rows > m.shard_runs || (m.complete && rows != m.shard_runs)) {
    const size_t line = static_cast<size_t>(std::min(rows, m.shard_runs)) + 2;  // the first row too many or missing
    Refuse(label, line, common::Counted(rows, "row") + " where the shard " + (m.complete ? "has " : "has at most ") +
                                         std::to_string(m.shard_runs) + " (sweep.json says it is " +
                                         (m.complete ? "complete" : "unfinished") + ")");
  }
  for (size_t k = 0; k < t.rows.size(); ++k) {
    CheckRow(t.rows[k], m.shard.index + static_cast<std::int64_t>(k) * m.shard.count, m, kinds, label, k + 2);
  }
  return t;
}

ResultsTable ReadCheckedResults(const std::filesystem::path& dir, const SweepManifest& m) {
  const std::filesystem::path file = dir / kResultsName;
  return CheckResults(ReadResults(file), m, file.string());
}

std::vector<TimingRow> ReadCheckedTimings(const std::filesystem::path& dir, const SweepManifest& m) {
  const std::filesystem::path file = dir / kTimingsName;
  const std::string label = file.string();
  const std::optional<std::string> text = common::ReadFileText(file);
  if (!text) throw config::InputError("cannot read " + label);
  const std::vector<std::string_view> lines = CompleteLines(*text);
  if (lines.empty() || lines[0] != "index,wall_s") Refuse(label, 1, "not the header 'index,wall_s'");
  std::vector<TimingRow> out;
  std::int64_t next = 0;  // the lowest position in the shard a row may have
  for (size_t k = 1; k < lines.size(); ++k) {
    const std::string_view line = lines[k];
    const size_t comma = line.find(',');
    const std::string_view index = line.substr(0, comma);
    const std::string_view wall = comma == std::string_view::npos ? "" : line.substr(comma + 1);
    const std::optional<std::int64_t> run = CountCell(index);
    if (!run) Refuse(label, k + 1, "index " + Cell(index) + " is not a whole number");
    const std::int64_t i = *run;
    const std::int64_t position = (i - m.shard.index) / m.shard.count;
    if (i < m.shard.index || (i - m.shard.index) % m.shard.count != 0 || position >= m.shard_runs || position < next) {
      Refuse(label, k + 1, "run " + std::string(index) + " is not the shard's next run");
    }
    const std::optional<double> seconds = FiniteCell(wall);
    if (!seconds || *seconds < 0) Refuse(label, k + 1, "wall time " + Cell(wall) + " is not a finite number >= 0");
    next = position + 1;
    out.push_back({i, std::string(line) + "\n"});
  }
  return out;
}

}  // namespace testbed::sweep
