// Bullet dynamic plant. See dynamic_plant.h.
#include "engine/dynamic_plant.h"

#include <BulletDynamics/ConstraintSolver/btHinge2Constraint.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "controllers/robot_geometry.h"
#include "engine/bullet_shapes.h"
#include "engine/obstacle_motion.h"
#include "scene/scene_limits.h"
#include "scene/scene_validation.h"

namespace testbed::engine {
namespace {

using controllers::AckermannAngles;
using controllers::BicycleAngle;
using controllers::InputVector;
using controllers::StateVector;

// Broadphase groups: the ground meets the robot and free obstacles; kinematic obstacles
// meet the robot and free obstacles; free obstacles meet everything.
constexpr int kGroundGroup = 1;
constexpr int kRobotGroup = 2;
constexpr int kObstacleGroup = 4;
constexpr int kFreeObstacleGroup = 8;
constexpr int kAnyObstacle = kObstacleGroup | kFreeObstacleGroup;

// Collision objects carry what they are in their user indices.
enum ObjectKind { kGround = 0, kRobotPart = 1, kObstacle = 2 };
constexpr int kChassisPart = -1;

// Friction coefficient of the obstacles' surfaces (Bullet's default, made explicit); a
// robot–obstacle contact uses it times the tyre's (or chassis') dynamics.wheel_friction.
constexpr double kObstacleFriction = 0.5;

// A wheel as Bullet sees it: the Minkowski sum of a disc of radius r − w/2 in the wheel's
// x-z plane and a sphere of radius w/2 (the shape's margin): radius r, width w, a round
// tyre profile, axle along local y. On flat ground it touches in one point under the hub,
// as a tyre does. (A btCylinderShape touches along a line whose end points Bullet picks
// asymmetrically: the robot crept ~1 mm/s at rest and drifted in heading on straights.)
class WheelShape final : public btConvexInternalShape {
 public:
  WheelShape(double radius, double width) : disc_(static_cast<btScalar>(radius - width / 2)) {
    m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
    m_collisionMargin = static_cast<btScalar>(width / 2);
    m_implicitShapeDimensions = btVector3(disc_, 0, disc_);
    radius_ = static_cast<btScalar>(radius);
    width_ = static_cast<btScalar>(width);
  }
  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& d) const override {
    const btScalar n = btSqrt(d.x() * d.x() + d.z() * d.z());
    if (n < SIMD_EPSILON) return btVector3(0, 0, 0);  // along the axle: the whole disc
    return btVector3(d.x() * disc_ / n, 0, d.z() * disc_ / n);
  }
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* d, btVector3* out,
                                                         int count) const override {
    for (int i = 0; i < count; ++i) out[i] = localGetSupportingVertexWithoutMargin(d[i]);
  }
  // A solid cylinder of the wheel's radius and width.
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override {
    const btScalar axial = mass * radius_ * radius_ / 2;
    const btScalar diametral = mass * (3 * radius_ * radius_ + width_ * width_) / 12;
    inertia.setValue(diametral, axial, diametral);
  }
  // Exact box of the rotated disc plus the margin: along world axis i the disc reaches
  // disc·√(1 − a_i²), a the axle direction (Bullet's default does six support queries).
  void getAabb(const btTransform& t, btVector3& lo, btVector3& hi) const override {
    const btVector3 axle = t.getBasis().getColumn(1);
    btVector3 half;
    for (int i = 0; i < 3; ++i) {
      half[i] = disc_ * btSqrt(btMax(btScalar(0), 1 - axle[i] * axle[i])) + m_collisionMargin;
    }
    lo = t.getOrigin() - half;
    hi = t.getOrigin() + half;
  }
  void setMargin(btScalar) override {}  // the margin is the tyre's half width
  const char* getName() const override { return "Wheel"; }

 private:
  btScalar disc_, radius_ = 0, width_ = 0;
};

// Hinge2 angular axes of btGeneric6DofSpring2Constraint: 3 = wheel spin (frame x, the
// axle), 5 = steering (frame z, up). Bullet's angle about that axis is positive for a
// clockwise turn of the wheel seen from above; ours (φ, left turn) is counter-clockwise,
// so joint angles, limits and servo targets are negated at this boundary.
constexpr int kSteerAxis = 5;
btScalar ToJoint(double steer) { return static_cast<btScalar>(-steer); }

btVector3 Bt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}
Eigen::Vector3d Eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }


int DrivenWheelMask(scene::DriveType drive) {
  switch (drive) {
    case scene::DriveType::kRear: return 0b1100;
    case scene::DriveType::kFront: return 0b0011;
    case scene::DriveType::kAll: return 0b1111;
  }
  return 0b1100;
}

}  // namespace

config::MaybeIssue ValidateDynamicModel(const DynamicPlantModel& m) {
  if (config::MaybeIssue issue = scene::ValidatePhysicsStep(m.dt)) return issue;
  if (config::MaybeIssue issue = scene::ValidateRobot(m.robot)) return issue;
  if (config::MaybeIssue issue = scene::ValidateDynamics(m.dynamics, m.robot)) return issue;
  return scene::ValidateObstacles(m.obstacles);
}

struct DynamicPlant::Impl {
  DynamicPlantModel model;
  // The ground and every obstacle against the five robot bodies.
  btDefaultCollisionConfiguration configuration{PoolsFor(5 * (model.obstacles.size() + 1) + 8)};
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};

  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  btRigidBody ground{btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &ground_shape)};
  std::unique_ptr<btBoxShape> chassis_shape;
  std::unique_ptr<btRigidBody> chassis;
  std::unique_ptr<WheelShape> wheel_shape;
  std::array<std::unique_ptr<btRigidBody>, kWheelCount> wheels;
  std::array<std::unique_ptr<btHinge2Constraint>, 2> joints;        // front: steer + spin
  std::array<std::unique_ptr<btHingeConstraint>, 2> rear_joints;    // rear: spin only
  std::vector<std::unique_ptr<btConvexShape>> obstacle_shapes;
  std::vector<std::unique_ptr<btRigidBody>> obstacles;
  std::vector<double> obstacle_z;             // centre height above the ground (m)
  std::vector<btVector3> obstacle_velocity;   // set before each solve (m/s)

  Eigen::Vector3d axle_in_chassis;  // rear-axle midpoint in the chassis frame (m)
  double effective_mass = 0;        // kg, see Step
  int driven_mask = 0;
  int driven_count = 0;
  DriveState drive;
  Eigen::Vector2d disturbance = Eigen::Vector2d::Zero();  // (m/s², rad/s), see SetDisturbance
  std::array<double, kWheelCount> torque{};
  std::vector<PlantContact> contacts;
  StateVector measured = StateVector::Zero();  // read back after every step
  long step = 0;

  explicit Impl(const DynamicPlantModel& m) : model(m) {}
  ~Impl();
  void Build(const StateVector& s0);
  void SetUpWorld();
  void BuildChassis(const btTransform& robot_frame);
  void BuildWheels(const btTransform& robot_frame, double steer);
  void AddRearJoint(int wheel, const btVector3& anchor, const btVector3& axle);
  void AddFrontJoint(int wheel, const btVector3& anchor, const btVector3& axle,
                     std::array<double, 2> limits, double start);
  void SetStartMotion(const btTransform& robot_frame, const StateVector& s0);
  void SetUpDrive(const StateVector& s0);
  void BuildObstacles();
  void InstallTickCallbacks();
  std::unique_ptr<btRigidBody> MakeBody(double mass, btCollisionShape* shape,
                                        const btTransform& pose, int group, int mask,
                                        bool kinematic = false);
  void CollectContacts();
  Eigen::Vector3d Heading() const;
  double LongitudinalSpeed() const;
  Eigen::Vector2d SteeringAngles() const;
  StateVector Measure() const;
};

DynamicPlant::Impl::~Impl() {
  for (auto& j : joints)
    if (j) world.removeConstraint(j.get());
  for (auto& j : rear_joints)
    if (j) world.removeConstraint(j.get());
  for (auto& o : obstacles) world.removeRigidBody(o.get());
  for (auto& w : wheels)
    if (w) world.removeRigidBody(w.get());
  if (chassis) world.removeRigidBody(chassis.get());
  world.removeRigidBody(&ground);
}

std::unique_ptr<btRigidBody> DynamicPlant::Impl::MakeBody(double mass, btCollisionShape* shape,
                                                          const btTransform& pose, int group,
                                                          int mask, bool kinematic) {
  btVector3 inertia(0, 0, 0);
  if (mass > 0) shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass), nullptr, shape,
                                                inertia);
  info.m_startWorldTransform = pose;
  auto body = std::make_unique<btRigidBody>(info);
  if (kinematic) {  // before the world sees it, so it is filed as moving, not static
    body->setCollisionFlags((body->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                            btCollisionObject::CF_KINEMATIC_OBJECT);
  }
  // Every body stays awake: sleeping would make the run depend on Bullet's thresholds.
  body->setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(body.get(), group, mask);
  return body;
}

namespace {
// Robot frame: origin at the rear-axle midpoint at axle height, x forward, z up.
btTransform RobotFrame(const StateVector& s0, double wheel_radius) {
  const btQuaternion heading(btVector3(0, 0, 1), static_cast<btScalar>(s0[controllers::kTheta]));
  return btTransform(heading, btVector3(static_cast<btScalar>(s0[controllers::kX]),
                                        static_cast<btScalar>(s0[controllers::kY]),
                                        static_cast<btScalar>(wheel_radius)));
}
}  // namespace

// In this order (bodies and constraints are added to the world as they are made, and
// Bullet's results depend on that order).
void DynamicPlant::Impl::Build(const StateVector& s0) {
  SetUpWorld();
  const btTransform robot_frame = RobotFrame(s0, model.robot.wheel_radius);
  BuildChassis(robot_frame);
  BuildWheels(robot_frame, s0[controllers::kPhi]);
  SetStartMotion(robot_frame, s0);
  SetUpDrive(s0);
  BuildObstacles();
  InstallTickCallbacks();
}

void DynamicPlant::Impl::SetUpWorld() {
  const scene::DynamicsConfig& d = model.dynamics;
  world.setGravity(btVector3(0, 0, static_cast<btScalar>(-d.gravity)));
  world.getSolverInfo().m_numIterations = d.solver_iterations;
  world.setForceUpdateAllAabbs(false);  // the ground never moves; everything else is active

  ground.setFriction(static_cast<btScalar>(d.ground_friction));
  ground.setUserIndex(kGround);
  world.addRigidBody(&ground, kGroundGroup, kRobotGroup | kFreeObstacleGroup);
}

// The chassis: the body box, bottom at axle height.
void DynamicPlant::Impl::BuildChassis(const btTransform& robot_frame) {
  const scene::RobotConfig& r = model.robot;
  const scene::DynamicsConfig& d = model.dynamics;
  const controllers::RobotGeometry geometry = scene::GeometryOf(r);
  const Eigen::Vector3d chassis_centre = controllers::BodyCentreInAxleFrame(geometry);
  axle_in_chassis = -chassis_centre;
  const btVector3 half(static_cast<btScalar>(r.body.length / 2),
                       static_cast<btScalar>(r.body.width / 2),
                       static_cast<btScalar>(r.body.height / 2));
  chassis_shape = std::make_unique<btBoxShape>(half);
  chassis_shape->setMargin(static_cast<btScalar>(scene::kChassisMargin));
  const double chassis_mass = r.mass - kWheelCount * d.wheel_mass;
  chassis = MakeBody(chassis_mass, chassis_shape.get(),
                     robot_frame * btTransform(btQuaternion::getIdentity(), Bt(chassis_centre)),
                     kRobotGroup, kGroundGroup | kAnyObstacle);
  chassis->setUserIndex(kRobotPart);
  chassis->setUserIndex2(kChassisPart);
  chassis->setFriction(static_cast<btScalar>(d.wheel_friction));
}

// The wheels, axle along their local y, centres on the axles, jointed to the chassis
// (front: steering and spin; rear: spin), the front pair turned to `steer` (rad).
void DynamicPlant::Impl::BuildWheels(const btTransform& robot_frame, double steer) {
  const scene::RobotConfig& r = model.robot;
  const scene::DynamicsConfig& d = model.dynamics;
  const controllers::RobotGeometry geometry = scene::GeometryOf(r);
  const btVector3 left = robot_frame.getBasis() * btVector3(0, 1, 0);
  wheel_shape = std::make_unique<WheelShape>(r.wheel_radius, r.wheel_width);
  const std::array<Eigen::Vector3d, kWheelCount> centres = controllers::WheelCentresInAxleFrame(geometry);
  const Eigen::Vector2d lo = AckermannAngles(-r.max_steer, r.wheelbase, r.track);
  const Eigen::Vector2d hi = AckermannAngles(r.max_steer, r.wheelbase, r.track);
  const Eigen::Vector2d start_angles = AckermannAngles(steer, r.wheelbase, r.track);
  for (int i = 0; i < kWheelCount; ++i) {
    const btTransform pose = robot_frame * btTransform(btQuaternion::getIdentity(), Bt(centres[static_cast<size_t>(i)]));
    wheels[i] = MakeBody(d.wheel_mass, wheel_shape.get(), pose, kRobotGroup,
                         kGroundGroup | kAnyObstacle);
    wheels[i]->setUserIndex(kRobotPart);
    wheels[i]->setUserIndex2(i);
    wheels[i]->setFriction(static_cast<btScalar>(d.wheel_friction));

    if (i >= 2) {
      AddRearJoint(i, pose.getOrigin(), left);
    } else {
      AddFrontJoint(i, pose.getOrigin(), left, {lo[i], hi[i]}, start_angles[i]);
    }
  }
  // Start steered: the joint frames were fixed at zero steering, so turning the front
  // wheel bodies about the vertical now sets the joints' angles.
  for (int i = 0; i < 2; ++i) {
    btTransform pose = wheels[i]->getWorldTransform();
    pose.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(start_angles[i])) *
                     pose.getRotation());
    wheels[i]->setCenterOfMassTransform(pose);  // also updates the world inertia
  }
}

// Rear: a plain hinge about the axle (lighter for the solver than a Hinge2 with its
// steering locked).
void DynamicPlant::Impl::AddRearJoint(int wheel, const btVector3& anchor, const btVector3& axle) {
  const btTransform to_chassis = chassis->getCenterOfMassTransform().inverse();
  auto& joint = rear_joints[static_cast<size_t>(wheel - 2)];
  joint = std::make_unique<btHingeConstraint>(*chassis, *wheels[static_cast<size_t>(wheel)],
                                              to_chassis * anchor, btVector3(0, 0, 0),
                                              to_chassis.getBasis() * axle, btVector3(0, 1, 0));
  world.addConstraint(joint.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
}

// Front: a Hinge2 (spin about the axle, steering about the vertical) with the suspension
// locked, its steering between `limits` (rad, at the wheel; {for −max_steer, for
// +max_steer}) driven by a servo, starting at `start` (rad).
void DynamicPlant::Impl::AddFrontJoint(int wheel, const btVector3& anchor, const btVector3& axle,
                                       std::array<double, 2> limits, double start) {
  const scene::DynamicsConfig& d = model.dynamics;
  btVector3 hub = anchor, up(0, 0, 1), spin_axis = axle;
  auto& joint = joints[static_cast<size_t>(wheel)];
  joint = std::make_unique<btHinge2Constraint>(*chassis, *wheels[static_cast<size_t>(wheel)], hub,
                                               up, spin_axis);
  btHinge2Constraint& j = *joint;
  j.setLinearLowerLimit(btVector3(0, 0, 0));  // suspension travel locked
  j.setLinearUpperLimit(btVector3(0, 0, 0));
  j.enableSpring(2, false);
  j.setLowerLimit(ToJoint(limits[1]));
  j.setUpperLimit(ToJoint(limits[0]));
  j.enableMotor(kSteerAxis, true);
  j.setServo(kSteerAxis, true);
  j.setTargetVelocity(kSteerAxis, static_cast<btScalar>(d.steer_rate));
  j.setMaxMotorForce(kSteerAxis, static_cast<btScalar>(d.steer_torque));
  j.setServoTarget(kSteerAxis, ToJoint(start));
  world.addConstraint(&j, /*disableCollisionsBetweenLinkedBodies=*/true);
}

// Start moving as one rigid body turning about the bicycle's centre: yaw rate
  // v·tan φ / L, each body at v_axle + ω × r, each wheel rolling (v_hub / r about its axle)
// and turning with the chassis. Otherwise a steered start would slip its tyres at t = 0.
void DynamicPlant::Impl::SetStartMotion(const btTransform& robot_frame, const StateVector& s0) {
  const scene::RobotConfig& r = model.robot;
  const btVector3 forward = robot_frame.getBasis() * btVector3(1, 0, 0);
  const btVector3 velocity = forward * static_cast<btScalar>(s0[controllers::kV]);
  const double yaw_rate = s0[controllers::kV] * std::tan(s0[controllers::kPhi]) / r.wheelbase;
  const btVector3 omega(0, 0, static_cast<btScalar>(yaw_rate));
  const btVector3 axle_point = robot_frame.getOrigin();
  const auto body_velocity = [&](const btRigidBody& b) {
    return velocity + omega.cross(b.getCenterOfMassPosition() - axle_point);
  };
  chassis->setLinearVelocity(body_velocity(*chassis));
  chassis->setAngularVelocity(omega);
  for (int i = 0; i < kWheelCount; ++i) {
    const btVector3 hub_velocity = body_velocity(*wheels[i]);
    const btVector3 axle_dir = wheels[i]->getWorldTransform().getBasis().getColumn(1);
    const btVector3 forward_dir = axle_dir.cross(btVector3(0, 0, 1));  // wheel's rolling direction
    const btScalar rolling = hub_velocity.dot(forward_dir) / static_cast<btScalar>(r.wheel_radius);
    wheels[i]->setLinearVelocity(hub_velocity);
    wheels[i]->setAngularVelocity(axle_dir * rolling + omega);
  }
}

// Effective mass for the drive feedforward: translation of every body plus the spin of
// the four wheels (I_axle / r² each); the driven wheels; the drive's references.
void DynamicPlant::Impl::SetUpDrive(const StateVector& s0) {
  const scene::RobotConfig& r = model.robot;
  const btVector3 wheel_inertia = wheels[0]->getLocalInertia();
  effective_mass = r.mass + kWheelCount * wheel_inertia.y() / (r.wheel_radius * r.wheel_radius);
  driven_mask = DrivenWheelMask(model.dynamics.drive);
  for (int i = 0; i < kWheelCount; ++i) driven_count += (driven_mask >> i) & 1;
  drive.speed_ref = s0[controllers::kV];
  drive.steer_ref = s0[controllers::kPhi];
}

// Obstacles: kinematic bodies, whose poses are set by SetObstacles and velocities just
// before every solve (see the pre-tick callback); or, with a mass, free upright bodies
// that start on their motions.
void DynamicPlant::Impl::BuildObstacles() {
  for (size_t i = 0; i < model.obstacles.size(); ++i) {
    const scene::ShapeConfig& shape = model.obstacles[i].shape;
    const double mass = model.obstacles[i].mass;
    obstacle_shapes.push_back(MakeObstacleShape(shape));
    const double yaw_o = shape.type == scene::ShapeType::kBox ? shape.yaw : 0.0;
    obstacle_z.push_back(0.5 * scene::TopHeight(shape));
    const Eigen::Vector2d p = MotionStart(model.obstacles[i].motion);
    const btTransform pose(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw_o)),
                           Bt(Eigen::Vector3d(p.x(), p.y(), obstacle_z.back())));
    auto body = mass > 0
                    ? MakeBody(mass, obstacle_shapes.back().get(), pose, kFreeObstacleGroup,
                               kRobotGroup | kGroundGroup | kAnyObstacle)
                    : MakeBody(0, obstacle_shapes.back().get(), pose, kObstacleGroup,
                               kRobotGroup | kFreeObstacleGroup, /*kinematic=*/true);
    if (mass > 0) {
      body->setAngularFactor(btVector3(0, 0, 0));  // upright, yaw kept: the 2-D shape holds
      const Eigen::Vector2d v0 = ObstacleVelocity(model.obstacles[i].motion, 0.0);
      body->setLinearVelocity(Bt(Eigen::Vector3d(v0.x(), v0.y(), 0)));
    }
    body->setFriction(static_cast<btScalar>(kObstacleFriction));
    body->setUserIndex(kObstacle);
    body->setUserIndex2(static_cast<int>(i));
    obstacles.push_back(std::move(body));
    obstacle_velocity.emplace_back(0, 0, 0);
  }
}

// Before each solve the kinematic obstacles get their velocities; after it the contacts
// are collected.
void DynamicPlant::Impl::InstallTickCallbacks() {
  world.setInternalTickCallback(
      [](btDynamicsWorld* w, btScalar) {
        auto* self = static_cast<Impl*>(w->getWorldUserInfo());
        for (size_t i = 0; i < self->obstacles.size(); ++i) {
          if (!self->obstacles[i]->isKinematicObject()) continue;  // free bodies move alone
          self->obstacles[i]->setLinearVelocity(self->obstacle_velocity[i]);
          self->obstacles[i]->setAngularVelocity(btVector3(0, 0, 0));
        }
      },
      this, /*isPreTick=*/true);
  world.setInternalTickCallback(
      [](btDynamicsWorld* w, btScalar) { static_cast<Impl*>(w->getWorldUserInfo())->CollectContacts(); },
      this, /*isPreTick=*/false);
}

// After the solve: every robot–obstacle manifold point at distance ≤ 0 or carrying an
// impulse; per obstacle the point with the largest normal impulse.
void DynamicPlant::Impl::CollectContacts() {
  contacts.clear();
  const int manifolds = dispatcher.getNumManifolds();
  for (int k = 0; k < manifolds; ++k) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(k);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    if (a->getUserIndex() == kObstacle) std::swap(a, b);
    if (a->getUserIndex() != kRobotPart || b->getUserIndex() != kObstacle) continue;
    const bool swapped = a != m->getBody0();
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const btManifoldPoint& pt = m->getContactPoint(p);
      // Touching, or stopped just short of it by the solver's speculative contact.
      if (pt.getDistance() > 0 && !(pt.getAppliedImpulse() > 0)) continue;
      const int obstacle = b->getUserIndex2();
      auto it = std::find_if(contacts.begin(), contacts.end(),
                             [&](const PlantContact& c) { return c.obstacle == obstacle; });
      if (it == contacts.end()) {
        it = contacts.insert(contacts.end(), PlantContact{});
        it->obstacle = obstacle;
        it->impulse = -1.0;  // below any applied impulse: the first point is taken
      }
      if (pt.getAppliedImpulse() > it->impulse.value()) {
        it->robot_part = a->getUserIndex2();
        it->point = Eig(swapped ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
        it->impulse = pt.getAppliedImpulse();
      }
    }
  }
  std::sort(contacts.begin(), contacts.end(),
            [](const PlantContact& x, const PlantContact& y) { return x.obstacle < y.obstacle; });
}

Eigen::Vector3d DynamicPlant::Impl::Heading() const {
  const btVector3 x = chassis->getWorldTransform().getBasis().getColumn(0);
  Eigen::Vector3d h(x.x(), x.y(), 0);
  const double n = h.norm();
  return n > 0 ? Eigen::Vector3d(h / n) : Eigen::Vector3d::UnitX();
}

double DynamicPlant::Impl::LongitudinalSpeed() const {
  const btTransform& t = chassis->getWorldTransform();
  const btVector3 lever = t.getBasis() * Bt(axle_in_chassis);
  const btVector3 v = chassis->getLinearVelocity() + chassis->getAngularVelocity().cross(lever);
  return Heading().dot(Eig(v));
}

// Reads the state the controller sees from the bodies and joints (see Plant::Measured).
StateVector DynamicPlant::Impl::Measure() const {
  const btTransform& t = chassis->getWorldTransform();
  const btVector3 axle = t * Bt(axle_in_chassis);
  const Eigen::Vector3d h = Heading();
  StateVector s;
  s << axle.x(), axle.y(), std::atan2(h.y(), h.x()), LongitudinalSpeed(),
      BicycleAngle(SteeringAngles(), model.robot.wheelbase, model.robot.track);
  return s;
}

Eigen::Vector2d DynamicPlant::Impl::SteeringAngles() const {
  Eigen::Vector2d angles;
  for (int i = 0; i < 2; ++i) {
    btHinge2Constraint& j = *joints[static_cast<size_t>(i)];
    j.calculateTransforms();
    angles[i] = -j.getAngle1();
  }
  return angles;
}

namespace {
// Checked before Bullet sees anything, so a throw leaves nothing half-built.
const DynamicPlantModel& Validated(const DynamicPlantModel& model, const StateVector& s0,
                                   const std::optional<config::ValidationProof>& proof) {
  if (proof) return model;
  config::ThrowIfIssue("DynamicPlant", ValidateDynamicModel(model));
  config::ThrowIfIssue("DynamicPlant", scene::ValidateStart(s0, model.robot));
  return model;
}
}  // namespace

DynamicPlant::DynamicPlant(const DynamicPlantModel& model, const StateVector& s0,
                           std::optional<config::ValidationProof> proof)
    : impl_(std::make_unique<Impl>(Validated(model, s0, proof))) {
  impl_->Build(s0);
  impl_->measured = impl_->Measure();
}

DynamicPlant::~DynamicPlant() = default;

void DynamicPlant::SetObstacles(const std::vector<Eigen::Vector2d>& centres,
                                const std::vector<Eigen::Vector2d>& velocities) {
  Impl& m = *impl_;
  if (centres.size() != m.obstacles.size() || velocities.size() != m.obstacles.size()) {
    throw std::invalid_argument("DynamicPlant::SetObstacles: expected " +
                                std::to_string(m.obstacles.size()) + " obstacles, got " +
                                std::to_string(centres.size()) + " centres and " +
                                std::to_string(velocities.size()) + " velocities");
  }
  for (size_t i = 0; i < centres.size(); ++i) {
    if (!centres[i].allFinite() || !velocities[i].allFinite()) {
      throw std::invalid_argument("DynamicPlant::SetObstacles: obstacle " + std::to_string(i) +
                                  " has a non-finite position or velocity");
    }
    if (!m.obstacles[i]->isKinematicObject()) continue;  // a free body: physics moves it
    btTransform pose = m.obstacles[i]->getWorldTransform();
    pose.setOrigin(Bt(Eigen::Vector3d(centres[i].x(), centres[i].y(), m.obstacle_z[i])));
    m.obstacles[i]->setWorldTransform(pose);
    m.obstacle_velocity[i] = Bt(Eigen::Vector3d(velocities[i].x(), velocities[i].y(), 0));
  }
}

void DynamicPlant::Step(const InputVector& u) {
  Impl& m = *impl_;
  if (!u.allFinite()) {
    // Nothing non-finite may reach Bullet; the runner sees the NaN state and reports it.
    m.measured.setConstant(std::numeric_limits<double>::quiet_NaN());
    ++m.step;
    return;
  }
  const scene::RobotConfig& r = m.model.robot;
  const scene::DynamicsConfig& d = m.model.dynamics;
  const double dt = m.model.dt;

  m.drive.steer_ref = std::clamp(m.drive.steer_ref + u[controllers::kSteerRate] * dt, -r.max_steer, r.max_steer);
  const Eigen::Vector2d targets = AckermannAngles(m.drive.steer_ref, r.wheelbase, r.track);
  for (int i = 0; i < 2; ++i) m.joints[i]->setServoTarget(kSteerAxis, ToJoint(targets[i]));

  m.drive.speed_ref += u[controllers::kAccel] * dt;
  const double v = m.measured[controllers::kV];
  const double force = m.effective_mass * (u[controllers::kAccel] + d.speed_gain * (m.drive.speed_ref - v));
  const double wanted = force * r.wheel_radius / m.driven_count;
  const double per_wheel = std::clamp(wanted, -d.max_wheel_torque, d.max_wheel_torque);
  // Anti-windup (back-calculation): at the torque limit the reference is pulled back to
  // the speed error the limited torque corresponds to, so it cannot run away from v.
  // Never behind v in the direction of the saturation: a command beyond the limit would
  // otherwise leave the reference lagging, and the robot would brake once it eased off.
  if (per_wheel != wanted && d.speed_gain > 0) {
    const double force_limited = per_wheel * m.driven_count / r.wheel_radius;
    const double back = (force_limited / m.effective_mass - u[controllers::kAccel]) / d.speed_gain;
    m.drive.speed_ref = v + (per_wheel > 0 ? std::max(0.0, back) : std::min(0.0, back));
  }
  for (int i = 0; i < kWheelCount; ++i) {
    const bool driven = (m.driven_mask >> i) & 1;
    m.torque[i] = driven ? per_wheel : 0.0;
    if (!driven) continue;
    const btVector3 axle = m.wheels[i]->getWorldTransform().getBasis().getColumn(1);
    const btVector3 tau = axle * static_cast<btScalar>(per_wheel);
    m.wheels[i]->applyTorque(tau);
    m.chassis->applyTorque(-tau);
  }
  if (m.disturbance.x() != 0.0 || m.disturbance.y() != 0.0) {
    const btVector3 heading = m.chassis->getWorldTransform().getBasis().getColumn(0);
    m.chassis->applyCentralForce(heading * static_cast<btScalar>(r.mass * m.disturbance.x()));
    const double yaw_inertia = 1.0 / static_cast<double>(m.chassis->getInvInertiaDiagLocal().z());
    m.chassis->applyTorque(
        btVector3(0, 0, static_cast<btScalar>(yaw_inertia * m.disturbance.y() / m.model.yaw_disturbance_time)));
  }
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation, no dropped time.
  m.world.stepSimulation(static_cast<btScalar>(dt), 0);
  ++m.step;
  m.measured = m.Measure();
}

void DynamicPlant::SetDisturbance(const Eigen::Vector2d& disturbance) { impl_->disturbance = disturbance; }

StateVector DynamicPlant::Measured() const { return impl_->measured; }

double DynamicPlant::time() const { return static_cast<double>(impl_->step) * impl_->model.dt; }

double DynamicPlant::tilt() const {
  const btVector3 up = impl_->chassis->getWorldTransform().getBasis().getColumn(2);
  return std::acos(std::clamp(static_cast<double>(up.z()), -1.0, 1.0));
}

const std::vector<PlantContact>& DynamicPlant::StepContacts() const { return impl_->contacts; }

const DriveState& DynamicPlant::drive() const { return impl_->drive; }

double DynamicPlant::wheel_torque(int wheel) const {
  if (wheel < 0 || wheel >= kWheelCount)
    throw std::out_of_range("DynamicPlant::wheel_torque: wheel " + std::to_string(wheel));
  return impl_->torque[static_cast<size_t>(wheel)];
}

namespace {
controllers::BodyPose PoseOf(const btRigidBody& body) {
  const btTransform& t = body.getWorldTransform();
  const btQuaternion q = t.getRotation();
  controllers::BodyPose pose;
  pose.position = Eig(t.getOrigin());
  pose.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  return pose;
}
}  // namespace

controllers::BodyPose DynamicPlant::chassis_pose() const { return PoseOf(*impl_->chassis); }

controllers::BodyPose DynamicPlant::wheel_pose(int wheel) const {
  if (wheel < 0 || wheel >= kWheelCount)
    throw std::out_of_range("DynamicPlant::wheel_pose: wheel " + std::to_string(wheel));
  return PoseOf(*impl_->wheels[static_cast<size_t>(wheel)]);
}

namespace {
// Overwrites (*out)[i] with value(body i) for every free obstacle body; `what` names the
// caller in the error for a list of the wrong length.
template <class Value>
void OverwriteFree(const std::vector<std::unique_ptr<btRigidBody>>& bodies, const char* what,
                   std::vector<Eigen::Vector2d>* out, Value value) {
  if (out->size() != bodies.size()) {
    throw std::invalid_argument(std::string("DynamicPlant::") + what + ": expected " +
                                std::to_string(bodies.size()) + " obstacles, got " +
                                std::to_string(out->size()));
  }
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i]->isKinematicObject()) continue;
    const btVector3 v = value(*bodies[i]);
    (*out)[i] = Eigen::Vector2d(v.x(), v.y());
  }
}
}  // namespace

void DynamicPlant::FreeObstacleCentres(std::vector<Eigen::Vector2d>* centres) const {
  OverwriteFree(impl_->obstacles, "FreeObstacleCentres", centres,
                [](const btRigidBody& b) { return b.getWorldTransform().getOrigin(); });
}

void DynamicPlant::FreeObstacleVelocities(std::vector<Eigen::Vector2d>* velocities) const {
  OverwriteFree(impl_->obstacles, "FreeObstacleVelocities", velocities,
                [](const btRigidBody& b) { return b.getLinearVelocity(); });
}

std::optional<controllers::RobotBodyPoses> DynamicPlant::BodyPoses() const {
  controllers::RobotBodyPoses poses;
  poses.chassis = chassis_pose();
  for (int i = 0; i < kWheelCount; ++i) poses.wheels[static_cast<size_t>(i)] = wheel_pose(i);
  return poses;
}

Eigen::Vector2d DynamicPlant::steering_angles() const { return impl_->SteeringAngles(); }

}  // namespace testbed::engine
