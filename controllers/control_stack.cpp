#include "controllers/control_stack.h"

#include <stdexcept>

#include "controllers/cbf_filter.h"
#include <utility>

namespace testbed::controllers {
namespace {

struct StackState final : ControllerState {
  std::unique_ptr<ControllerState> nominal;
  std::vector<std::unique_ptr<ControllerState>> filters;
};

}  // namespace

ControlStack::ControlStack(std::shared_ptr<const Controller> nominal,
                           std::vector<std::unique_ptr<InputFilter>> filters)
    : nominal_(std::move(nominal)), filters_(std::move(filters)) {
  if (!nominal_) throw std::invalid_argument("ControlStack: no nominal controller");
  for (const auto& f : filters_) {
    if (!f) throw std::invalid_argument("ControlStack: a filter is null");
  }
}

std::unique_ptr<ControllerState> ControlStack::MakeState() const {
  auto state = std::make_unique<StackState>();
  state->nominal = nominal_->MakeState();
  for (const auto& f : filters_) state->filters.push_back(f->MakeState());
  return state;
}

std::vector<double> ControlStack::RunValues(const ControllerState& state) const {
  return nominal_->RunValues(*static_cast<const StackState&>(state).nominal);
}

ControlOutput ControlStack::NonFinite(const Observation& obs, ControllerState* state) const {
  ControlOutput out = nominal_->Compute(obs, static_cast<StackState&>(*state).nominal.get());
  out.u_nominal = out.u;
  return out;
}

ControlOutput ControlStack::DoCompute(const Observation& obs, ControllerState* state) const {
  StackState& s = static_cast<StackState&>(*state);
  ControlOutput out = nominal_->Compute(obs, s.nominal.get());
  out.u_nominal = out.u;
  for (size_t i = 0; i < filters_.size(); ++i) filters_[i]->Filter(obs, &out, s.filters[i].get());
  return out;
}

ControlStack MakeControlStack(const ControllerConfig& config, const StackSetting& setting,
                              std::optional<config::ValidationProof> proof, std::shared_ptr<const Controller> nominal) {
  std::vector<std::unique_ptr<InputFilter>> filters;
  if (const auto* cbf = std::get_if<CbfFilterConfig>(&config.safety_filter)) {
    filters.push_back(
        std::make_unique<CbfFilter>(*cbf, setting.limits, setting.wheelbase, setting.control_period, proof));
  }
  if (!nominal) nominal = MakeController(config, setting.wheelbase, proof);
  return ControlStack(std::move(nominal), std::move(filters));
}

}  // namespace testbed::controllers
