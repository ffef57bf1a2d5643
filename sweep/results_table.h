// results.csv of a sweep: one row per run — its index, what it varied, every scalar
// metric, the run values of its methods' laws (the union over the methods, e.g. SDRE's
// riccati_failures) and its outcome — with numbers in the shortest text that reads back
// exactly, empty cells for what a run does not have. Rows are single lines (RFC 4180 quoting;
// line breaks in reasons become spaces), so a complete row is a complete line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/metrics.h"

namespace testbed::sweep {

// In precedence order: a run is the first of these that applies.
enum class Outcome { kError, kNumericalFailure, kCollision, kNotReached, kSuccess };
const char* OutcomeName(Outcome outcome);          // "error", "numerical_failure", ...
std::optional<Outcome> OutcomeFromName(std::string_view name);
inline constexpr int kOutcomeCount = 5;

// error: the run did not complete (its reason says why); numerical_failure: it stopped on
// numerical trouble; collision: a contact; not_reached: no contact but the goal never
// reached; success: reached without a contact (admissibility has its own column).
Outcome OutcomeOf(const engine::RunMetrics& metrics);

// What a metric cell holds: true/false, a whole number >= 0, a number (std::from_chars,
// "inf" and "nan" included), or any text.
enum class CellKind { kBool, kCount, kNumber, kText };

struct MetricColumn {
  std::string name;
  CellKind kind;
  bool always;  // never empty in a run that ran (else empty where a run lacks it)
};

// The metric columns, in order, between the varied columns and `outcome`, `reason`: the
// fixed ones with the laws' run values (`law`, numbers, empty where a run's law has none)
// where SDRE's riccati_failures has always stood, after inadmissible_control_steps.
std::vector<MetricColumn> MetricColumnKinds(const std::vector<std::string>& law);
std::vector<std::string> MetricColumns(const std::vector<std::string>& law);  // their names

// The columns of one limit of admissibility (engine::LimitName: a, omega, v, phi): the
// control steps that broke it, and the worst |value| while broken (its unit).
std::string LimitStepsColumn(const std::string& limit);  // "limit_<limit>_steps"
std::string LimitWorstColumn(const std::string& limit);  // "limit_<limit>_worst"

// The cells of MetricColumns(law) for a run's metrics.
std::vector<std::string> MetricCells(const engine::RunMetrics& metrics, const std::vector<std::string>& law);

// The header: index, `varied`, MetricColumns(law), outcome, reason.
std::vector<std::string> HeaderColumns(const std::vector<std::string>& varied, const std::vector<std::string>& law);

// The law columns of a header written by HeaderColumns (what stands between
// inadmissible_control_steps and control_steps); nothing when it has neither.
std::optional<std::vector<std::string>> LawColumnsOf(const std::vector<std::string>& header);

// One CSV line with its newline; cells with a comma, quote or line break are quoted.
std::string CsvLine(const std::vector<std::string>& cells);

// The cells of one line (without its newline). Returns nothing for malformed quoting.
std::optional<std::vector<std::string>> ParseCsvLine(std::string_view line);

// The complete lines of `text` (each ending in '\n'), without their newlines: a line cut
// off by a kill is not one.
std::vector<std::string_view> CompleteLines(std::string_view text);

// What a cell holds, read as the outputs write it: a whole number of at most 18 digits
// (counts, indices), or a number (std::from_chars: "inf" and "nan" too); nothing for
// another cell.
std::optional<std::int64_t> CountCell(std::string_view cell);
std::optional<double> NumberCell(std::string_view cell);

// The finite number a number cell holds (checked: results_check.h), or nothing for an
// empty cell, "nan" or "inf" (left out of quantiles and figures).
std::optional<double> FiniteCell(std::string_view cell);

// The run index a results.csv or timings.csv row starts with; nothing for another cell.
std::optional<std::int64_t> RowIndex(std::string_view line);

// A results.csv read back: its header and complete rows.
struct ResultsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The index of column `name`; throws config::InputError when absent.
  size_t Column(const std::string& name) const;
  std::optional<size_t> FindColumn(const std::string& name) const;
};

// Reads `path`; throws config::InputError naming the file and line when a row is
// malformed or has another number of cells than the header.
ResultsTable ReadResults(const std::filesystem::path& path);

// The same from a file's text, `label` naming it in messages.
ResultsTable ParseResults(std::string_view text, const std::string& label);

}  // namespace testbed::sweep
