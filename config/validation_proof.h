// Proof, handed down by scene::ValidScene, that a configuration was checked by its
// validation function as part of a whole scene: the constructors of what a run builds
// (plants, collision world, controllers, filters) skip their own check when given one.
// Only a ValidScene can make one, so holding one means the check ran.
#pragma once

namespace testbed::scene {
class ValidScene;
}  // namespace testbed::scene

namespace testbed::config {

class ValidationProof {
 private:
  ValidationProof() = default;
  friend class scene::ValidScene;
};

}  // namespace testbed::config
