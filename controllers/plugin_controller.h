// A control law from a shared library through the C interface of
// plugin/controller_plugin.h: the library is loaded and its entry points and ABI checked
// when the controller is built, and a probe instance is created and destroyed with the
// scene's params (so bad params are found at load); each run then creates its own
// instance. Its diagnostics are what the plug-in declares, written as "plugin.NAME".
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "config/validation_proof.h"
#include "controllers/controller.h"
#include "plugin/controller_plugin.h"

namespace testbed::common {
class SharedLibrary;
}  // namespace testbed::common

namespace testbed::controllers {

// Why a plug-in cannot declare this name ("" when it can): 1 to 64 of a-z, 0-9 and '_', and
// none of `taken`. The testbed writes it as "plugin.NAME", so it meets none of its own.
std::string PluginNameProblem(const std::string& name, const std::vector<std::string>& taken);

// The params map as the JSON text create() receives: plain scalars that read as integers,
// numbers or booleans become those, null stays null, everything else a string.
std::string ParamsJson(const config::Node& params);

class PluginController final : public Controller {
 public:
  // Throws config::ConfigError naming `library` (cannot be loaded, no entry point, another
  // ABI major), `library_sha256` (the file no longer matches) or `params` (create refused
  // them, with the plug-in's message), whatever the proof; the proof spares the rest.
  PluginController(const ControllerConfig& config, double wheelbase,
                   std::optional<config::ValidationProof> proof = std::nullopt);
  ~PluginController() override;

  // The library as loaded: its path and SHA-256.
  const std::string& library() const { return library_path_; }
  const std::string& library_sha256() const { return sha256_; }

  // Creates the run's instance: throws LawError when create fails now.
  std::unique_ptr<ControllerState> MakeState() const override;
  const LawDiagnostics& Diagnostics() const override { return diagnostics_; }
  std::vector<double> RunValues(const ControllerState& state) const override;

 protected:
  // Throws LawError when compute reports an error or returns a non-finite input.
  ControlOutput DoCompute(const Observation& obs, ControllerState* state) const override;

 private:
  class InstanceState;

  std::shared_ptr<const common::SharedLibrary> library_;
  const testbed_controller_plugin_api* api_ = nullptr;
  std::string library_path_;
  std::string label_;  // "plug-in NAME (PATH)", for messages
  std::string sha256_;
  std::string params_json_;
  LawDiagnostics diagnostics_;
  std::vector<std::string> declared_;  // the names as the probe declared them (step, then run)
};

}  // namespace testbed::controllers
