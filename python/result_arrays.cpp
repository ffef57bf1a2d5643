#include "python/result_arrays.h"

#include <pybind11/numpy.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "outputs/metrics_json.h"
#include "outputs/trajectory_csv.h"

namespace testbed::python {
namespace py = pybind11;
namespace {

std::vector<std::string> SplitCsvLine(std::string_view line) {
  std::vector<std::string> cells(1);
  for (const char c : line) {
    if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

// A cell as a number ("" is NaN: a clearance without obstacles); false when it is text.
bool Number(const std::string& cell, double* x) {
  if (cell.empty()) {
    *x = std::nan("");
    return true;
  }
  char* end = nullptr;
  *x = std::strtod(cell.c_str(), &end);
  return end && *end == '\0';
}

}  // namespace

py::dict TrajectoryColumns(const scene::Scene& scene, const engine::RunResult& result) {
  // From the CSV text itself, so that the arrays hold exactly what trajectory.csv does.
  const std::string text = outputs::TrajectoryCsv(scene, result);
  std::vector<std::vector<std::string>> rows;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    rows.push_back(SplitCsvLine(std::string_view(text).substr(start, end - start)));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  py::dict columns;
  if (rows.empty()) return columns;
  const std::vector<std::string>& header = rows.front();
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size() - 1);
  for (size_t c = 0; c < header.size(); ++c) {
    py::array_t<double> values(n);
    double* v = values.mutable_data();
    bool numeric = true;
    for (py::ssize_t r = 0; r < n && numeric; ++r) numeric = Number(rows[static_cast<size_t>(r) + 1][c], &v[r]);
    if (numeric) {
      columns[py::str(header[c])] = values;
      continue;
    }
    py::list texts;
    for (py::ssize_t r = 0; r < n; ++r) texts.append(rows[static_cast<size_t>(r) + 1][c]);
    columns[py::str(header[c])] = py::module_::import("numpy").attr("array")(texts, py::arg("dtype") = "str");
  }
  return columns;
}

py::dict MetricsDict(const scene::Scene& scene, const engine::RunMetrics& metrics) {
  const std::string text = outputs::MetricsJson(scene, metrics).dump();
  return py::module_::import("json").attr("loads")(text).cast<py::dict>();
}

py::dict ResultDict(const scene::Scene& scene, const engine::RunResult& result, const std::optional<std::string>& out) {
  py::dict r;
  r["metrics"] = MetricsDict(scene, result.metrics);
  r["trajectory"] = TrajectoryColumns(scene, result);
  r["out"] = out ? py::object(py::str(*out)) : py::object(py::none());
  return r;
}

}  // namespace testbed::python
