// Names of the scene enums, as they are spelled in scene files and in run outputs
// (docs/scene-format.md). The loader parses with the same tables, so the spellings
// cannot drift apart.
#include "engine/scene.h"

namespace testbed::engine {

std::string_view ToString(PlantType type) {
  switch (type) {
    case PlantType::kKinematic: return "kinematic";
    case PlantType::kDynamic: return "dynamic";
  }
  return "?";
}

std::string_view ToString(DriveType type) {
  switch (type) {
    case DriveType::kRear: return "rear";
    case DriveType::kFront: return "front";
    case DriveType::kAll: return "all";
  }
  return "?";
}

std::string_view ToString(CameraMode camera) {
  switch (camera) {
    case CameraMode::kTopDown: return "top_down";
    case CameraMode::kChase: return "chase";
    case CameraMode::kPerspective: return "perspective";
  }
  return "?";
}

std::string_view ToString(FrameOutput frames) {
  switch (frames) {
    case FrameOutput::kNone: return "none";
    case FrameOutput::kAll: return "all";
    case FrameOutput::kEvery: return "every";
    case FrameOutput::kLast: return "last";
  }
  return "?";
}

std::string_view ToString(MotionType type) {
  switch (type) {
    case MotionType::kFixed: return "fixed";
    case MotionType::kConstantVelocity: return "constant_velocity";
    case MotionType::kConstantAcceleration: return "constant_acceleration";
    case MotionType::kCircular: return "circular";
    case MotionType::kWaypoints: return "waypoints";
  }
  return "?";
}

double TopHeight(const ShapeConfig& shape) {
  switch (shape.type) {
    case ShapeType::kCylinder: return shape.height;
    case ShapeType::kBox: return shape.size.z();
    case ShapeType::kSphere: return 2 * shape.radius;
  }
  return 0.0;
}

}  // namespace testbed::engine
