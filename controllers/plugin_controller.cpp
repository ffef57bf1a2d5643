#include "controllers/plugin_controller.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cstddef>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "common/file_sha256.h"
#include "common/shared_library.h"
#include "config/config_issue.h"
#include "config/range.h"
#include "config/scalars.h"

namespace testbed::controllers {
namespace {

constexpr uint32_t kErrorCapacity = 1024;  // bytes of a plug-in's message, NUL included
// The table as ABI 1.0 has it: later minors append fields, which older plug-ins lack.
constexpr size_t kTableSize10 = offsetof(testbed_controller_plugin_api, destroy) + sizeof(void (*)(void*));
constexpr uint32_t kMostNames = 1024;      // declared columns of each kind

[[noreturn]] void Refuse(const char* key, const std::string& message) {
  throw config::ConfigError("plug-in", config::Issue(key, message));
}

// The message a plug-in left in `buffer`, however it ended.
std::string Message(char* buffer, uint32_t capacity) {
  buffer[capacity - 1] = '\0';
  return buffer[0] ? std::string(buffer) : std::string("(no message)");
}

nlohmann::ordered_json JsonOf(const config::Node& n) {
  switch (n.kind) {
    case config::Node::Kind::kNull: return nullptr;
    case config::Node::Kind::kSequence: {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      for (const config::Node& item : n.items) a.push_back(JsonOf(item));
      return a;
    }
    case config::Node::Kind::kMap: {
      nlohmann::ordered_json o = nlohmann::ordered_json::object();
      for (const config::Node::Entry& e : n.entries) o[e.key] = JsonOf(e.value);
      return o;
    }
    case config::Node::Kind::kScalar: break;
  }
  if (n.quoted) return n.text;
  if (config::IsBoolText(n.text)) return n.text == "true";
  if (config::IsIntegerText(n.text)) {
    long long v = 0;
    const auto [end, ec] = std::from_chars(n.text.data(), n.text.data() + n.text.size(), v);
    if (ec == std::errc() && end == n.text.data() + n.text.size()) return v;
  }
  if (config::IsNumberText(n.text)) {
    const double v = std::strtod(n.text.c_str(), nullptr);
    if (std::isfinite(v)) return v;
  }
  return n.text;
}

// The names a plug-in declared, checked, with "plugin." before each.
std::vector<DiagnosticColumn> DeclaredColumns(const char* const* names, uint32_t count, const char* what,
                                              std::vector<std::string>* taken) {
  if (count > kMostNames) Refuse("params", "the plug-in declares " + std::to_string(count) + " " + what + ", at most " + std::to_string(kMostNames));
  if (count > 0 && names == nullptr) Refuse("params", std::string("the plug-in declares ") + what + " but gives no names");
  std::vector<DiagnosticColumn> columns;
  for (uint32_t i = 0; i < count; ++i) {
    if (names[i] == nullptr) Refuse("params", std::string("the plug-in's ") + what + " name " + std::to_string(i) + " is null");
    const std::string name(names[i], strnlen(names[i], 65));
    if (const std::string problem = PluginNameProblem(name, *taken); !problem.empty()) {
      Refuse("params", std::string("the plug-in declares ") + what + " " + config::Quoted(name) + ": " + problem);
    }
    taken->push_back(name);
    columns.push_back({"plugin." + name, DiagnosticColumn::Kind::kNumber, {}});
  }
  return columns;
}

std::string Number(double v) { return config::MessageNumber(v); }

// Every name a declaration gives (step columns, then run values), each read up to 65
// characters (a valid one has at most 64), the counts bounded as the probe's were.
std::vector<std::string> Declared(const testbed_declaration& d) {
  std::vector<std::string> names;
  const auto add = [&names](const char* const* list, uint32_t count) {
    for (uint32_t i = 0; list && i < count && i <= kMostNames; ++i) {
      names.emplace_back(list[i] ? std::string(list[i], strnlen(list[i], 65)) : std::string());
    }
  };
  add(d.step_columns, d.step_column_count);
  add(d.run_values, d.run_value_count);
  return names;
}

}  // namespace

std::string PluginNameProblem(const std::string& name, const std::vector<std::string>& taken) {
  if (name.empty() || name.size() > 64) return "a name is 1 to 64 characters";
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return "only a-z, 0-9 and '_' may be in a name";
  }
  for (const std::string& t : taken) {
    if (t == name) return "declared twice";
  }
  return {};
}

std::string ParamsJson(const config::Node& params) {
  try {
    return JsonOf(params).dump();
  } catch (const nlohmann::json::exception&) {  // JSON text is UTF-8; YAML passed the bytes through
    throw config::ConfigError("plug-in", config::Issue("params", "holds text that is not valid UTF-8"));
  }
}

// One run's instance and the buffers its calls fill.
class PluginController::InstanceState final : public ControllerState {
 public:
  InstanceState(std::shared_ptr<const common::SharedLibrary> library, const testbed_controller_plugin_api* api,
                void* created, size_t steps, size_t runs)
      : library_(std::move(library)), api_(api), instance(created), step(steps), run(runs, 0.0) {}
  ~InstanceState() override { api_->destroy(instance); }

 private:
  std::shared_ptr<const common::SharedLibrary> library_;  // outlives the instance
  const testbed_controller_plugin_api* api_;

 public:
  void* instance;
  std::vector<testbed_obstacle> obstacles;
  std::vector<double> step;
  std::vector<double> run;
  char error[kErrorCapacity] = {};
};

PluginController::PluginController(const ControllerConfig& config, double wheelbase,
                                   std::optional<config::ValidationProof> proof) {
  const PluginConfig* plugin = &CheckedLaw<PluginConfig>(config, wheelbase, proof, "PluginController");
  library_path_ = plugin->library;
  const std::optional<std::string> sha = common::FileSha256(library_path_);
  if (!sha) Refuse("library", "cannot read '" + library_path_ + "'");
  sha256_ = *sha;
  if (!plugin->library_sha256.empty() && plugin->library_sha256 != sha256_) {
    Refuse("library_sha256", "'" + library_path_ + "' has changed since the scene was written: its SHA-256 is " +
                                 sha256_ + ", the scene's " + plugin->library_sha256);
  }
  try {
    library_ = common::SharedLibrary::Open(library_path_);
  } catch (const std::runtime_error& e) {
    Refuse("library", std::string("cannot load it: ") + e.what());
  }
  const auto entry = reinterpret_cast<testbed_controller_plugin_fn>(library_->Symbol(TESTBED_PLUGIN_ENTRY));
  if (!entry) Refuse("library", "'" + library_path_ + "' exports no " TESTBED_PLUGIN_ENTRY "() (is it a testbed plug-in?)");
  api_ = entry();
  if (!api_ || api_->size < 3 * sizeof(uint32_t)) Refuse("library", TESTBED_PLUGIN_ENTRY "() returned no entry points");
  if (api_->abi_major != TESTBED_PLUGIN_ABI_MAJOR) {
    Refuse("library", "built for plug-in ABI " + std::to_string(api_->abi_major) + "." + std::to_string(api_->abi_minor) +
                          "; this testbed loads ABI " + std::to_string(TESTBED_PLUGIN_ABI_MAJOR) + ".x");
  }
  if (api_->size < kTableSize10 || !api_->create || !api_->compute || !api_->destroy) {
    Refuse("library", "its entry points are incomplete (create, compute and destroy are all needed)");
  }
  label_ = "plug-in " + std::string(api_->name ? std::string(api_->name, strnlen(api_->name, 64)) : "(unnamed)") +
           " (" + library_path_ + ")";
  params_json_ = ParamsJson(plugin->params);
  // The probe: checks the params and learns the declared columns.
  testbed_declaration declaration{};
  declaration.size = sizeof declaration;
  char error[kErrorCapacity] = {};
  void* probe = api_->create(params_json_.c_str(), &declaration, error, kErrorCapacity);
  if (!probe) Refuse("params", "the plug-in refused them: " + Message(error, kErrorCapacity));
  try {
    std::vector<std::string> taken;
    diagnostics_.step = DeclaredColumns(declaration.step_columns, declaration.step_column_count, "step column", &taken);
    diagnostics_.run = DeclaredColumns(declaration.run_values, declaration.run_value_count, "run value", &taken);
    declared_ = Declared(declaration);
  } catch (...) {
    api_->destroy(probe);
    throw;
  }
  api_->destroy(probe);
}

PluginController::~PluginController() = default;

std::unique_ptr<ControllerState> PluginController::MakeState() const {
  testbed_declaration declaration{};
  declaration.size = sizeof declaration;
  char error[kErrorCapacity] = {};
  void* instance = api_->create(params_json_.c_str(), &declaration, error, kErrorCapacity);
  if (!instance) throw LawError("plug-in '" + library_path_ + "': create failed: " + Message(error, kErrorCapacity));
  auto state = std::make_unique<InstanceState>(library_, api_, instance, diagnostics_.step.size(), diagnostics_.run.size());
  if (Declared(declaration) != declared_) throw LawError(label_ + ": an instance declared other columns than the first");
  return state;
}

std::vector<double> PluginController::RunValues(const ControllerState& state) const {
  return static_cast<const InstanceState&>(state).run;
}

ControlOutput PluginController::DoCompute(const Observation& obs, ControllerState* state) const {
  InstanceState& s = static_cast<InstanceState&>(*state);
  s.obstacles.resize(obs.obstacles.size());
  for (size_t i = 0; i < obs.obstacles.size(); ++i) {
    const ObstacleObservation& from = obs.obstacles[i];
    testbed_obstacle& to = s.obstacles[i];
    to.size = sizeof to;
    to.x = from.centre.x();
    to.y = from.centre.y();
    to.vx = from.velocity.x();
    to.vy = from.velocity.y();
    to.is_box = from.footprint.kind == ObstacleFootprint::Kind::kBox;
    to.radius = from.footprint.radius;
    to.half_x = from.footprint.half_extents.x();
    to.half_y = from.footprint.half_extents.y();
    to.yaw = from.footprint.yaw;
    to.bounding_radius = FootprintDiscRadius(from.footprint);
    to.seen = from.seen;
    to.age = from.age;
  }
  testbed_observation o{};
  o.size = sizeof o;
  o.time = obs.time;
  o.x = obs.state[kX];
  o.y = obs.state[kY];
  o.theta = obs.state[kTheta];
  o.v = obs.state[kV];
  o.phi = obs.state[kPhi];
  o.goal_x = obs.goal.x();
  o.goal_y = obs.goal.y();
  o.goal_tolerance = obs.goal_tolerance;
  o.max_accel = obs.limits.max_accel;
  o.max_steer_rate = obs.limits.max_steer_rate;
  o.max_speed = obs.limits.max_speed;
  o.max_steer = obs.limits.max_steer;
  o.control_period = obs.control_period;
  o.wheelbase = obs.robot.wheelbase;
  o.body_length = obs.robot.body_length;
  o.body_width = obs.robot.body_width;
  o.body_rear_overhang = obs.robot.body_rear_overhang;
  o.obstacle_count = static_cast<uint32_t>(s.obstacles.size());
  o.obstacle_stride = sizeof(testbed_obstacle);
  o.obstacles = s.obstacles.data();

  std::fill(s.step.begin(), s.step.end(), std::numeric_limits<double>::quiet_NaN());
  testbed_result r{};
  r.size = sizeof r;
  r.step_values = s.step.data();
  r.run_values = s.run.data();
  s.error[0] = '\0';
  r.error = s.error;
  r.error_capacity = kErrorCapacity;
  if (api_->compute(s.instance, &o, &r) != 0) {
    throw LawError(label_ + " failed at t = " + Number(obs.time) + " s: " + Message(s.error, kErrorCapacity));
  }
  if (!std::isfinite(r.a) || !std::isfinite(r.omega)) {
    throw LawError(label_ + " returned a non-finite input at t = " + Number(obs.time) +
                   " s (a = " + Number(r.a) + ", omega = " + Number(r.omega) + ")");
  }
  ControlOutput out;
  out.u = InputVector(r.a, r.omega);
  out.step_values = s.step;
  return out;
}

}  // namespace testbed::controllers
