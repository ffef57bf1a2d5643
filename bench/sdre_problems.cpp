// Recording the SDRE problems from the product's runner, the random states, SB02MD.
#include "bench/sdre_problems.h"

#include <Eigen/Dense>
#include <algorithm>
#include <numbers>
#include <random>
#include <stdexcept>
#include <variant>

#include "controllers/bicycle_model.h"
#include "controllers/cost_shaping.h"
#include "controllers/riccati_diagnostics.h"
#include "controllers/sdc_factorization.h"
#include "engine/simulation.h"
#include "math/care_solver.h"
#include "math/quantile.h"
#include "scene/scene_loader.h"

#ifndef TESTBED_SOURCE_DIR
#error "TESTBED_SOURCE_DIR must name the source tree (for scenes/)"
#endif

namespace testbed::bench {
namespace {

namespace ctl = testbed::controllers;

const ctl::SdreConfig& SdreOf(const scene::Scene& scene, const std::string& path) {
  const auto* sdre = std::get_if<ctl::SdreConfig>(&scene.controller.law);
  if (sdre == nullptr) throw std::invalid_argument(path + ": the controller is not SDRE");
  return *sdre;
}

SdreProblems WithBR(const Eigen::Vector2d& r_diag) {
  SdreProblems s;
  s.B = ctl::SdcB();
  s.R = r_diag.asDiagonal();
  s.G = s.B * s.R.inverse() * s.B.transpose();
  return s;
}

std::string PaperScenePath() {
  return std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml";
}

}  // namespace

// The controller computes A at the observation's state, which is the measured state the
// sample records, and reports the Q it used: the sequence is what it solved.
SdreProblems RecordSdreRun(const std::string& scene_path) {
  const scene::Scene scene = scene::LoadScene(scene_path);
  const ctl::SdreConfig& sdre = SdreOf(scene, scene_path);
  const ctl::SdcParams sdc{scene.robot.wheelbase, sdre.alpha, sdre.v_floor};
  SdreProblems s = WithBR(sdre.weights.r_diag);
  for (const engine::ControlSample& sample : engine::RunScene(scene).trajectory) {
    s.problems.push_back({ctl::SdcA(sample.state, sdc), ctl::RiccatiStepOf(sample.law_values).q_diag.asDiagonal()});
  }
  return s;
}

const SdreProblems& PaperRun() {
  static const SdreProblems run = RecordSdreRun(PaperScenePath());
  return run;
}

const SdreProblems& RandomStates() {
  static const SdreProblems states = [] {
    const std::string path = PaperScenePath();
    const scene::Scene scene = scene::LoadScene(path);
    const ctl::SdreConfig& sdre = SdreOf(scene, path);
    const ctl::SdcParams sdc{scene.robot.wheelbase, sdre.alpha, sdre.v_floor};
    const Eigen::Vector2d goal = scene.goal.position;
    SdreProblems s = WithBR(sdre.weights.r_diag);
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> pos(-5.0, 5.0),
        theta(-std::numbers::pi, std::numbers::pi), speed(-2.0, 2.0), steer(-0.6, 0.6);
    for (int i = 0; i < 1000; ++i) {
      ctl::StateVector x;
      x << pos(rng), pos(rng), theta(rng), speed(rng), steer(rng);
      const Eigen::Vector2d obstacle(pos(rng), pos(rng));
      const ctl::StateVector e = ctl::ErrorCoordinates(x, goal);
      const ctl::QDiagonal q = ctl::ShapedQDiagonal(
          sdre.cost, {sdre.weights.q_base, sdre.epsilon, e, x.head<2>(), obstacle});
      s.problems.push_back({ctl::SdcA(x, sdc), q.asDiagonal()});
    }
    return s;
  }();
  return states;
}

double Residual(const SdreProblems& s, const SdreProblem& p, const Mat5& P) {
  return math::CareRelativeResidual(p.A, s.B, p.Q, s.R, P);
}

double ClockOverheadNs() {
  static const double overhead = [] {
    std::vector<double> ns(1001);
    for (double& t : ns) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto t1 = std::chrono::steady_clock::now();
      t = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
    return Median(ns);
  }();
  return overhead;
}

double Median(std::vector<double> v) { return math::UnsortedQuantile(std::move(v), 0.5); }

#ifdef TESTBED_HAVE_SLICOT
extern "C" void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
                        const char* sort, const int* n, double* a, const int* lda, double* g,
                        const int* ldg, double* q, const int* ldq, double* rcond, double* wr,
                        double* wi, double* s, const int* lds, double* u, const int* ldu,
                        int* iwork, double* dwork, const int* ldwork, int* bwork, int* info,
                        long dico_len, long hinv_len, long uplo_len, long scal_len,
                        long sort_len);

int Sb02md::Solve(const Mat5& A, const Mat5& G, const Mat5& Q) {
  a = A;
  g = G;
  x = Q;
  const int n = kN, lds = kN2, ldw = kLdwork;
  sb02md_("C", "D", "U", "N", "S", &n, a.data(), &n, g.data(), &n, x.data(), &n, &rcond, wr, wi,
          s.data(), &lds, u.data(), &lds, iwork, dwork, &ldw, bwork, &info, 1, 1, 1, 1, 1);
  return info;
}
#endif

}  // namespace testbed::bench
