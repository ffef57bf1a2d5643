#include "controllers/controller.h"

#include <limits>

#include "controllers/lqr_controller.h"
#include "controllers/plugin_controller.h"
#include "controllers/pure_pursuit_controller.h"
#include "controllers/sdre_controller.h"

namespace testbed::controllers {

const LawDiagnostics& Controller::Diagnostics() const {
  static const LawDiagnostics kNone;
  return kNone;
}

std::vector<double> Controller::RunValues(const ControllerState&) const { return {}; }

ControlOutput Controller::NonFinite(const Observation&, ControllerState*) const {
  ControlOutput out;
  out.step_values.assign(Diagnostics().step.size(), std::numeric_limits<double>::quiet_NaN());
  return out;
}

ControlOutput Controller::Compute(const Observation& obs, ControllerState* state) const {
  // Nothing sensible can be computed from a non-finite measurement: command zero.
  if (!obs.state.allFinite()) return NonFinite(obs, state);
  return DoCompute(obs, state);
}

std::unique_ptr<Controller> MakeController(const ControllerConfig& config, double wheelbase,
                                           std::optional<config::ValidationProof> proof) {
  // One factory per alternative of LawConfig, and no default: a law without one does not
  // compile.
  struct Factory {
    const ControllerConfig& config;
    double wheelbase;
    std::optional<config::ValidationProof> proof;
    std::unique_ptr<Controller> operator()(const SdreConfig&) const {
      return std::make_unique<SdreController>(config, wheelbase, proof);
    }
    std::unique_ptr<Controller> operator()(const LqrConfig&) const {
      return std::make_unique<LqrController>(config, wheelbase, proof);
    }
    std::unique_ptr<Controller> operator()(const PurePursuitConfig&) const {
      return std::make_unique<PurePursuitController>(config, wheelbase, proof);
    }
    std::unique_ptr<Controller> operator()(const PluginConfig&) const {
      return std::make_unique<PluginController>(config, wheelbase, proof);
    }
    // The Python module gives its law to the run (RunScene's `law`); nothing can build it here.
    std::unique_ptr<Controller> operator()(const PythonConfig&) const {
      throw config::ConfigError("controller", config::Issue("type", "is 'python': the law is a Python callable, which "
                                                                   "only the Python module can run (docs/python.md)"));
    }
  };
  return std::visit(Factory{config, wheelbase, proof}, config.law);
}

}  // namespace testbed::controllers
