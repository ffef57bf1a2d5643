#include "controllers/controller_config.h"

#include <numbers>

#include "config/schema.h"
#include "controllers/lqr_controller.h"

namespace testbed::controllers {
namespace {

using config::FieldInfo;
using config::kAtLeastOne;
using config::kNonNegative;
using config::kPositive;
using config::MapSchema;
using config::Tag;

const MapSchema<math::CareOptions>& RiccatiSchema() {
  using O = math::CareOptions;
  static const MapSchema<O> schema = MapSchema<O>()
      .Field("residual_tolerance", &O::residual_tolerance,
             {.range = kPositive, .doc = "accept P when its relative residual is at most this"})
      .Field("stability_margin", &O::stability_margin,
             {.range = kPositive,
              .doc = "required closed-loop margin (dimensionless, see `math/care_options.h`)"})
      .Field("max_newton_iterations", &O::max_newton_iterations,
             {.range = kAtLeastOne, .doc = "warm-start (Newton–Kleinman) budget"})
      .Field("max_sign_iterations", &O::max_sign_iterations,
             {.range = kAtLeastOne, .doc = "cold-start (matrix sign) budget"});
  return schema;
}

std::string Num(double v) { return config::MessageNumber(v); }

// Q, R and `riccati`, declared once for every law that solves a Riccati equation: they
// sit beside the law's own keys, after them.
template <class L>
MapSchema<L> WithWeights(MapSchema<L> schema) {
  using M5 = Eigen::Matrix<double, 5, 1>;
  using G = MapSchema<L>;
  return schema
      .template Field<M5>("Q", typename G::template Getter<M5>([](L& l) -> M5& { return l.weights.q_base; }),
                          {.unit = "1/m², 1/m², 1/rad², s²/m², 1/rad²", .range = kNonNegative,
                           .doc = "the base state weights, in state order", .shape = "[Qx, Qy, Qtheta, Qv, Qphi]"})
      .template Field<Eigen::Vector2d>(
          "R", typename G::template Getter<Eigen::Vector2d>([](L& l) -> Eigen::Vector2d& { return l.weights.r_diag; }),
          {.unit = "s⁴/m², s²/rad²",
           .range = {0.0, true, config::kPositive.hi, false, {}, "R must be positive definite"},
           .doc = "input weights", .shape = "[Ra, Romega]"})
      .template Map<math::CareOptions>(
          "riccati", typename G::template Getter<math::CareOptions>([](L& l) -> math::CareOptions& { return l.weights.riccati; }),
          RiccatiSchema(), {.doc = "acceptance thresholds of the Riccati solver"});
}

config::MaybeIssue CheckAlpha(const Eigen::Vector3d& alpha) {
  if (alpha[0] == alpha[1]) {
    return config::Issue("alpha", "alpha1 = alpha2 = " + Num(alpha[0]) +
                                      " makes the SDC pair (A, B) uncontrollable; choose alpha1 != alpha2");
  }
  if (alpha[2] == 0.0) {
    return config::Issue("alpha[2]", "alpha3 = 0 makes the SDC pair (A, B) uncontrollable (the "
                                     "heading loses its steering input); choose alpha3 != 0");
  }
  return std::nullopt;
}

}  // namespace

std::string_view LawName(const LawConfig& law) {
  return std::visit([](const auto& l) { return l.kName; }, law);
}

std::string_view CostName(const CostConfig& cost) {
  return std::visit([](const auto& c) { return c.kName; }, cost);
}

std::optional<std::string_view> CostNameOf(const ControllerConfig& config) {
  if (const auto* sdre = std::get_if<SdreConfig>(&config.law)) return CostName(sdre->cost);
  return std::nullopt;
}

const RiccatiWeights* WeightsOf(const LawConfig& law) {
  return WeightsOf(const_cast<LawConfig*>(&law));  // only reads
}

RiccatiWeights* WeightsOf(LawConfig* law) {
  if (auto* sdre = std::get_if<SdreConfig>(law)) return &sdre->weights;
  if (auto* lqr = std::get_if<LqrConfig>(law)) return &lqr->weights;
  return nullptr;
}

const MapSchema<PpfCost>& SchemaOf(Tag<PpfCost>) {
  static const MapSchema<PpfCost> schema = MapSchema<PpfCost>()
      .Field("w", &PpfCost::w, {.range = kPositive, .doc = "weight w"})
      .Field("s", &PpfCost::s, {.range = kNonNegative, .doc = "reliability coefficient s"})
      .Field("r_ob", &PpfCost::r_ob, {.unit = "m²", .range = kNonNegative, .doc = "added to s·d²"});
  return schema;
}

const MapSchema<Mohammadi2016Cost>& SchemaOf(Tag<Mohammadi2016Cost>) {
  static const MapSchema<Mohammadi2016Cost> schema = MapSchema<Mohammadi2016Cost>()
      .Field("w", &Mohammadi2016Cost::w, {.range = kPositive, .doc = "weight w (the paper quotes 1000)"})
      .Field("r_ob", &Mohammadi2016Cost::r_ob,
             {.unit = "m",
              .range = {0.0, true, config::kPositive.hi, false, {},
                        "it divides by r_ob + d, and d = 0 at an obstacle centre"},
              .doc = "added to the distance d"});
  return schema;
}

const MapSchema<Rostami2018Cost>& SchemaOf(Tag<Rostami2018Cost>) {
  static const MapSchema<Rostami2018Cost> schema = MapSchema<Rostami2018Cost>()
      .Field("m", &Rostami2018Cost::m, {.range = kNonNegative, .doc = "gain m"})
      .Field("z", &Rostami2018Cost::z, {.range = kPositive, .doc = "exponent z"})
      .Field("offset", &Rostami2018Cost::offset,
             {.unit = "m^z", .range = kPositive, .doc = "the `+ 0.1` of the denominator"});
  return schema;
}

const MapSchema<NoCost>& SchemaOf(Tag<NoCost>) {
  static const MapSchema<NoCost> schema;
  return schema;
}

const MapSchema<WorkingPoint>& SchemaOf(Tag<WorkingPoint>) {
  static const MapSchema<WorkingPoint> schema = MapSchema<WorkingPoint>()
      .Field("theta", &WorkingPoint::theta, {.unit = "rad", .doc = "heading"})
      .Field("v", &WorkingPoint::v, {.unit = "m/s", .doc = "speed"})
      .Field("phi", &WorkingPoint::phi,
             {.unit = "rad",
              .range = {-std::numbers::pi / 2, true, std::numbers::pi / 2, true, "pi/2",
                        "tan phi is singular there", "-pi/2"},
              .doc = "steering angle"});
  return schema;
}

const MapSchema<SdreConfig>& SchemaOf(Tag<SdreConfig>) {
  static const MapSchema<SdreConfig> schema = WithWeights(MapSchema<SdreConfig>()
      .Variant("cost", &SdreConfig::cost,
               {.what = "cost", .doc = "the shaping of Q(e), see \"Cost shaping\" below", .fields_in = "apf"})
      .Field("alpha", &SdreConfig::alpha,
             {.doc = "SDC weights; `alpha1 ≠ alpha2` and `alpha3 ≠ 0`, otherwise the SDC pair (A, B) is not controllable",
              .shape = "[alpha1, alpha2, alpha3]"})
      .Field("epsilon", &SdreConfig::epsilon,
             {.unit = "m²", .range = kPositive, .doc = "ε of `reg(z) = max(z, ε)`"})
      .Field("v_floor", &SdreConfig::v_floor,
             {.unit = "m/s", .range = kPositive, .doc = "floor of `|v|` inside A(s) only"}));
  return schema;
}

const MapSchema<LqrConfig>& SchemaOf(Tag<LqrConfig>) {
  static const MapSchema<LqrConfig> schema = WithWeights(MapSchema<LqrConfig>().Field(
      "working_point", &LqrConfig::working_point, {.doc = "the linearisation point"}));
  return schema;
}

const MapSchema<PurePursuitConfig>& SchemaOf(Tag<PurePursuitConfig>) {
  using P = PurePursuitConfig;
  static const MapSchema<P> schema = MapSchema<P>()
      .Field("lookahead", &P::lookahead,
             {.unit = "m", .range = kPositive, .doc = "the shortest distance the pursued arc is drawn over"})
      .Field("cruise_speed", &P::cruise_speed, {.unit = "m/s", .range = kPositive, .doc = "target speed far from the goal"})
      .Field("slow_radius", &P::slow_radius,
             {.unit = "m", .range = kPositive, .doc = "within it the target speed falls in proportion to the goal distance"})
      .Field("speed_gain", &P::speed_gain, {.unit = "1/s", .range = kPositive, .doc = "a = speed_gain·(v* − v)"})
      .Field("steer_gain", &P::steer_gain, {.unit = "1/s", .range = kPositive, .doc = "ω = steer_gain·(φ* − φ)"})
      .Field("ttc_brake", &P::ttc_brake,
             {.unit = "s", .range = kNonNegative,
              .doc = "target speed 0 while a shown obstacle's time to collision is below this"})
      .Field("margin", &P::margin,
             {.unit = "m", .range = kNonNegative, .doc = "added to the two bounding radii in the time to collision"});
  return schema;
}

const MapSchema<PluginConfig>& SchemaOf(Tag<PluginConfig>) {
  using P = PluginConfig;
  static const MapSchema<P> schema = MapSchema<P>()
      .Field("library", &P::library,
             {.doc = "the plug-in's shared library (relative: to the file that names it); loading a scene "
                     "that names one runs its code",
              .required = true,
              .path = true})
      .Field("library_sha256", &P::library_sha256,
             {.doc = "the library's SHA-256: written by `export` and into a run's scene.yaml; a library "
                     "that no longer matches is an error",
              .omit_default = true})
      .Field("params", &P::params, {.doc = "handed to the plug-in's create() as JSON; the plug-in checks them"});
  return schema;
}

const MapSchema<PythonConfig>& SchemaOf(Tag<PythonConfig>) {
  static const MapSchema<PythonConfig> schema = MapSchema<PythonConfig>().Field(
      "name", &PythonConfig::name,
      {.doc = "the Python callable's module and qualified name (written by the Python module, which gives "
              "the law; the command line cannot run such a scene)",
       .required = true});
  return schema;
}

const MapSchema<ControllerConfig>& SchemaOf(Tag<ControllerConfig>) {
  using C = ControllerConfig;
  static const MapSchema<C> schema = MapSchema<C>()
      .Variant("type", &C::law,
               {.what = "controller type",
                .doc = "SDRE with a shaped cost, the paper's LQR baseline linearised at `working_point`, "
                       "pure pursuit with time-to-collision braking, a plug-in, or a Python callable (docs/controllers.md)"})
      .Field("safety_filter", &C::safety_filter,
             {.doc = "changes the nominal input as little as possible to keep barrier conditions "
                     "(docs/cbf.md), e.g. {type: cbf}"});
  return schema;
}

config::MaybeIssue ValidateController(const ControllerConfig& c, double wheelbase) {
  if (config::MaybeIssue issue = SchemaOf(Tag<ControllerConfig>{}).Check(c)) return issue;
  if (const auto* sdre = std::get_if<SdreConfig>(&c.law)) return CheckAlpha(sdre->alpha);
  if (const auto* plugin = std::get_if<PluginConfig>(&c.law)) {
    if (plugin->library.empty()) return config::Issue("library", "names no library");
    return std::nullopt;
  }
  const auto* lqr_config = std::get_if<LqrConfig>(&c.law);
  if (!lqr_config) return std::nullopt;
  const WorkingPoint& wp = lqr_config->working_point;
  const RiccatiWeights& w = lqr_config->weights;
  const LqrSolution lqr = SolveLqr(wp, wheelbase, w.q_base, w.r_diag, w.riccati);
  if (lqr.status == math::CareStatus::kOk) return std::nullopt;
  return config::Issue(std::vector<std::string>{"working_point", "type"},
                       "no stabilising Riccati solution at the working point (theta = " + Num(wp.theta) +
                           " rad, v = " + Num(wp.v) + " m/s, phi = " + Num(wp.phi) +
                           " rad, wheelbase " + Num(wheelbase) + " m): " +
                           std::string(math::ToString(lqr.status)) + "; choose another working point");
}

}  // namespace testbed::controllers
