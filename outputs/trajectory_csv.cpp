#include "outputs/trajectory_csv.h"

#include <algorithm>
#include <limits>

#include "outputs/number_text.h"

namespace testbed::outputs {

using engine::ControlSample;
using engine::ObstacleConfig;
using engine::Scene;

namespace {

void AppendRow(std::string* out, const ControlSample& s) {
  auto field = [out](double v) {
    AppendNumber(out, v);
    out->push_back(',');
  };
  field(s.time);
  for (int i = 0; i < 5; ++i) field(s.state[i]);
  for (int i = 0; i < 2; ++i) field(s.commanded[i]);
  for (int i = 0; i < 2; ++i) field(s.applied[i]);
  if (const std::optional<double> least = LeastClearance(s)) {
    field(*least);
  } else {
    out->push_back(',');  // no obstacle, no clearance: an empty cell
  }
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    field(s.obstacles[i].x());
    field(s.obstacles[i].y());
    field(s.clearances[i]);
  }
  for (int i = 0; i < 5; ++i) field(s.q_diag[i]);
  out->append(math::ToString(s.status));
  out->push_back(',');
  AppendNumber(out, s.relative_residual);
  out->append(s.fallback ? ",1\n" : ",0\n");
}

}  // namespace

std::optional<double> LeastClearance(const ControlSample& s) {
  if (s.clearances.empty()) return std::nullopt;
  return *std::min_element(s.clearances.begin(), s.clearances.end());
}

std::string ObstacleColumn(const std::string& obstacle, const char* field) {
  return "obstacle." + obstacle + "." + field;
}

std::string TrajectoryCsv(const Scene& scene, const std::vector<ControlSample>& trajectory) {
  std::string out = "t,x,y,theta,v,phi,a_cmd,omega_cmd,a,omega,clearance,";
  for (const ObstacleConfig& ob : scene.obstacles) {
    for (const char* field : {"x", "y", "clearance"}) out += ObstacleColumn(ob.name, field) + ",";
  }
  out += "q_x,q_y,q_theta,q_v,q_phi,riccati_status,riccati_residual,fallback\n";
  out.reserve(out.size() + trajectory.size() * (220 + 60 * scene.obstacles.size()));
  for (const ControlSample& s : trajectory) AppendRow(&out, s);
  return out;
}

}  // namespace testbed::outputs
