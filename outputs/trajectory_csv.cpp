#include "outputs/trajectory_csv.h"

#include <cstdio>

namespace testbed::outputs {

using engine::ControlSample;
using engine::ObstacleConfig;
using engine::Scene;

namespace {

void Append(std::string* out, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  out->append(buf);
}

void AppendRow(std::string* out, const ControlSample& s) {
  auto field = [out](double v) {
    Append(out, v);
    out->push_back(',');
  };
  field(s.time);
  for (int i = 0; i < 5; ++i) field(s.state[i]);
  for (int i = 0; i < 2; ++i) field(s.commanded[i]);
  for (int i = 0; i < 2; ++i) field(s.applied[i]);
  for (const Eigen::Vector2d& ob : s.obstacles) {
    field(ob.x());
    field(ob.y());
  }
  for (int i = 0; i < 5; ++i) field(s.q_diag[i]);
  out->append(math::ToString(s.status));
  out->push_back(',');
  Append(out, s.relative_residual);
  out->append(s.fallback ? ",1\n" : ",0\n");
}

}  // namespace

std::string TrajectoryCsv(const Scene& scene, const std::vector<ControlSample>& trajectory) {
  std::string out =
      "t,x,y,theta,v,phi,a_cmd,omega_cmd,a,omega,";
  for (const ObstacleConfig& ob : scene.obstacles) {
    out += ob.name + "_x," + ob.name + "_y,";
  }
  out += "q_x,q_y,q_theta,q_v,q_phi,riccati_status,riccati_residual,fallback\n";
  out.reserve(out.size() + trajectory.size() * 200);
  for (const ControlSample& s : trajectory) AppendRow(&out, s);
  return out;
}

}  // namespace testbed::outputs
