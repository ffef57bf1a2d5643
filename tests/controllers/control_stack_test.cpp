// A nominal controller followed by input filters: each filter sees the input so far, the
// nominal input is kept, and every part keeps its own state.
#include "controllers/control_stack.h"

#include <gtest/gtest.h>

#include "controllers/sdre_controller.h"

namespace testbed::controllers {
namespace {

// Counts its calls in its own state and scales the input.
class ScalingFilter final : public InputFilter {
 public:
  explicit ScalingFilter(double factor) : factor_(factor) {}
  struct Calls final : ControllerState {
    int n = 0;
  };
  std::unique_ptr<ControllerState> MakeState() const override { return std::make_unique<Calls>(); }
  void Filter(const Observation&, ControlOutput* out, ControllerState* state) const override {
    ++static_cast<Calls&>(*state).n;
    out->u *= factor_;
  }

 private:
  double factor_;
};

Observation At(const StateVector& s) {
  Observation obs;
  obs.state = s;
  obs.goal = Eigen::Vector2d(3, 1);
  return obs;
}

TEST(ControlStack, FiltersApplyInOrderToTheNominalInput) {
  std::vector<std::unique_ptr<InputFilter>> filters;
  filters.push_back(std::make_unique<ScalingFilter>(0.5));
  filters.push_back(std::make_unique<ScalingFilter>(3.0));
  const ControlStack stack(std::make_unique<SdreController>(ControllerConfig{}, 0.5), std::move(filters));
  const SdreController alone(ControllerConfig{}, 0.5);
  const auto stack_state = stack.MakeState();
  const auto alone_state = alone.MakeState();
  for (const StateVector& s : {StateVector(-3, 3, 0.2, 0.5, 0.1), StateVector(-2.99, 3, 0.2, 0.5, 0.1)}) {
    const ControlOutput nominal = alone.Compute(At(s), alone_state.get());
    const ControlOutput out = stack.Compute(At(s), stack_state.get());
    EXPECT_EQ(out.u_nominal, nominal.u);  // the nominal state advanced as the controller's alone
    EXPECT_TRUE(out.u.isApprox(1.5 * nominal.u));
    EXPECT_EQ(out.warm_solve, nominal.warm_solve);
  }
}

TEST(ControlStack, WithoutFiltersItIsTheNominalController) {
  const ControlStack stack = MakeControlStack(ControllerConfig{}, StackSetting{});
  const SdreController alone(ControllerConfig{}, 0.5);
  const auto a = stack.MakeState(), b = alone.MakeState();
  const StateVector s(-3, 3, 0.2, 0.5, 0.1);
  const ControlOutput x = stack.Compute(At(s), a.get()), y = alone.Compute(At(s), b.get());
  EXPECT_EQ(x.u, y.u);
  EXPECT_EQ(x.u_nominal, y.u);
  EXPECT_EQ(RiccatiStepOf(x).q_diag, RiccatiStepOf(y).q_diag);
}

TEST(ControlStack, NonFiniteMeasurementReachesNoFilter) {
  std::vector<std::unique_ptr<InputFilter>> filters;
  filters.push_back(std::make_unique<ScalingFilter>(2.0));
  const ControlStack stack(std::make_unique<SdreController>(ControllerConfig{}, 0.5), std::move(filters));
  const auto state = stack.MakeState();
  const ControlOutput out = stack.Compute(At(StateVector(NAN, 3, 0.2, 0.5, 0.1)), state.get());
  EXPECT_TRUE(RiccatiStepOf(out).fallback);
  EXPECT_EQ(out.u, InputVector::Zero());
}

TEST(ControlStack, NeedsANominalController) {
  EXPECT_THROW(ControlStack(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::controllers
