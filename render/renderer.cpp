#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/render_output_config.h"
#include "config/view_region_config.h"
#include "render/mesh.h"
#include "render/mesh_library.h"

namespace testbed::render {
namespace {

using Mat4 = Eigen::Matrix4f;

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat3 normal_matrix;
out vec3 world_normal;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  world_normal = normal_matrix * normal;
})";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
uniform vec3 colour;
uniform vec3 light_dir;  // towards the light, unit
uniform int lit;
uniform float alpha;
out vec4 frag;
void main() {
  float d = lit == 1 ? max(dot(normalize(world_normal), light_dir), 0.0) : 1.0;
  float shade = lit == 1 ? 0.35 + 0.65 * d : 1.0;
  frag = vec4(colour * shade, alpha);
})";

GLuint Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

// Attribute 0 = position, 1 = normal, interleaved six floats per vertex, in the bound
// vertex array and buffer.
void SetVertexLayout() {
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
}

// A path kept on the GPU between frames: a frame's longer path appends only its new
// points, so that a run's trails cost each frame the points added since the last one.
// An obstacle and the robot while their footprints overlap.
const Eigen::Vector3f kContactRed(0.85f, 0.08f, 0.12f);
// Slower than this backwards (m/s) still counts as standing: a stopped robot's v is ±0.
constexpr double kReversing = 1e-3;

struct TrailBuffer {
  GLuint vao = 0, vbo = 0;
  size_t count = 0, capacity = 0;  // points uploaded, room for
  Eigen::Vector2d first = Eigen::Vector2d::Zero(), last = Eigen::Vector2d::Zero();
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
};

GpuMesh Upload(const Mesh& m) {
  GpuMesh g;
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vbo);
  glGenBuffers(1, &g.ebo);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(float)),
               m.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  SetVertexLayout();
  glBindVertexArray(0);
  g.count = static_cast<GLsizei>(m.indices.size());
  return g;
}

// A scene-named mesh, or none (vao == 0: the project's is drawn).
GpuMesh UploadIf(const std::optional<Mesh>& mesh) { return mesh ? Upload(*mesh) : GpuMesh{}; }

Mat4 Model(const controllers::BodyPose& b, const Eigen::Vector3d& scale) {
  Eigen::Affine3d t = Eigen::Translation3d(b.position) * b.orientation * Eigen::Scaling(scale);
  return t.matrix().cast<float>();
}

}  // namespace

struct Renderer::Impl {
  RenderConfig config;
  scene::Scene scene;
  GlContext* context = nullptr;
  GLuint program = 0;
  GLint u_mvp = -1, u_normal = -1, u_colour = -1, u_light = -1, u_lit = -1, u_alpha = -1;
  Eigen::Vector3d chase_eye = Eigen::Vector3d::Zero();  // kChase: where the camera is this frame (m)
  GpuMesh chassis, wheel, person, box, goal, sphere, chevron;
  // Scene-named meshes, drawn unscaled (metres); vao == 0 = the project's mesh.
  GpuMesh chassis_custom, wheel_custom;
  std::vector<GpuMesh> obstacle_custom;
  GLuint lines_vao = 0, lines_vbo = 0;
  std::vector<TrailBuffer> trails;  // the robot's, then each obstacle's
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0, resolve_fbo = 0, resolve_colour = 0;
  Mat4 view_proj = Mat4::Identity();
  std::vector<float> grid;  // line vertices (x, y, z, 0, 0, 1)

  void MakeProgram();
  void MakeFramebuffers();
  void MakeCamera();
  Mat4 Perspective(double fov_y_deg) const;
  static Mat4 LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);
  void FollowRobot(const WorldSnapshot& world);
  void MakeGrid();
  void Draw(const GpuMesh& m, const Mat4& model, const Eigen::Vector3f& colour, bool lit = true);
  void SetLineUniforms(const Eigen::Vector3f& colour);
  void DrawLines(const std::vector<float>& v, GLenum mode, const Eigen::Vector3f& colour);
  void DrawTrail(TrailBuffer* buffer, const std::vector<Eigen::Vector2d>& points, float z,
                 const Eigen::Vector3f& colour);
  // The steps of a frame, in this order.
  void BeginFrame(const WorldSnapshot& world);
  void DrawGround();
  void DrawTrails(const WorldSnapshot& world);
  void DrawGhosts(const WorldSnapshot& world);
  void DrawGoal();
  // Opaque obstacles, or (faded) those that hide the robot from the chase camera.
  void DrawObstacles(const WorldSnapshot& world, bool faded);
  bool HidesRobot(const WorldSnapshot& world, size_t i) const;
  void DrawRobot(const WorldSnapshot& world);
  Image ReadFrame();
};

void Renderer::Impl::MakeProgram() {
  const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer: shader program does not link");
  u_mvp = glGetUniformLocation(program, "mvp");
  u_normal = glGetUniformLocation(program, "normal_matrix");
  u_colour = glGetUniformLocation(program, "colour");
  u_light = glGetUniformLocation(program, "light_dir");
  u_lit = glGetUniformLocation(program, "lit");
  u_alpha = glGetUniformLocation(program, "alpha");
}

void Renderer::Impl::MakeFramebuffers() {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::clamp(config.samples, 1, std::max(1, max_samples));
  const int w = config.width, h = config.height;
  glGenFramebuffers(1, &msaa_fbo);
  glGenRenderbuffers(1, &msaa_colour);
  glGenRenderbuffers(1, &msaa_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
  const bool msaa_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glGenFramebuffers(1, &resolve_fbo);
  glGenRenderbuffers(1, &resolve_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour);
  const bool resolve_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!msaa_ok || !resolve_ok) {
    throw std::runtime_error("renderer: cannot create a " + std::to_string(w) + "x" +
                             std::to_string(h) + " framebuffer with " + std::to_string(samples) +
                             " samples");
  }
}

// Top-down orthographic: the bounds widened to the image's aspect, z in [-1, 20] m mapped
// so that higher is nearer.
void Renderer::Impl::MakeCamera() {
  const Eigen::Vector4d& b = config.bounds;
  double cx = 0.5 * (b[0] + b[2]), cy = 0.5 * (b[1] + b[3]);
  double hw = 0.5 * (b[2] - b[0]), hh = 0.5 * (b[3] - b[1]);
  const double aspect = static_cast<double>(config.width) / config.height;
  if (hw / hh < aspect) hw = hh * aspect; else hh = hw / aspect;
  constexpr double kZmin = -1, kZmax = 20;
  Mat4 p = Mat4::Zero();
  p(0, 0) = static_cast<float>(1 / hw);
  p(0, 3) = static_cast<float>(-cx / hw);
  p(1, 1) = static_cast<float>(1 / hh);
  p(1, 3) = static_cast<float>(-cy / hh);
  p(2, 2) = static_cast<float>(-2 / (kZmax - kZmin));
  p(2, 3) = static_cast<float>(1 + 2 * kZmin / (kZmax - kZmin));
  p(3, 3) = 1;
  view_proj = p;
  if (config.camera == config::CameraMode::kPerspective) {
    Eigen::Vector3d eye = config.eye, target = config.target;
    if ((eye - target).norm() < 1e-9) {
      // From the south-west, 42° above the horizon, far enough for the rectangle's
      // circumscribed sphere to fit the vertical field of view.
      constexpr double kFov = 45.0;
      const double radius = 0.5 * std::hypot(b[2] - b[0], b[3] - b[1]);
      const double distance = radius / std::sin(0.5 * kFov * std::numbers::pi / 180.0);
      target = Eigen::Vector3d(cx, cy, 0);
      eye = target + distance * Eigen::Vector3d(-0.55, -0.75, 0.85).normalized();
    }
    view_proj = Perspective(45.0) * LookAt(eye, target);
  }
}

// gluPerspective with the vertical field of view in degrees; near 0.1 m, far 500 m.
Mat4 Renderer::Impl::Perspective(double fov_y_deg) const {
  const double f = 1.0 / std::tan(0.5 * fov_y_deg * std::numbers::pi / 180.0);
  const double aspect = static_cast<double>(config.width) / config.height;
  constexpr double kNear = 0.1, kFar = 500;
  Mat4 p = Mat4::Zero();
  p(0, 0) = static_cast<float>(f / aspect);
  p(1, 1) = static_cast<float>(f);
  p(2, 2) = static_cast<float>((kFar + kNear) / (kNear - kFar));
  p(2, 3) = static_cast<float>(2 * kFar * kNear / (kNear - kFar));
  p(3, 2) = -1;
  return p;
}

// gluLookAt with z up.
Mat4 Renderer::Impl::LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d s = f.cross(up).normalized(), u = s.cross(f);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(eye);
  v(1, 3) = -u.dot(eye);
  v(2, 3) = f.dot(eye);
  return v.cast<float>();
}

// Behind the robot and above it, looking a little ahead of it.
void Renderer::Impl::FollowRobot(const WorldSnapshot& world) {
  const Eigen::Vector3d heading = world.robot.chassis.orientation * Eigen::Vector3d::UnitX();
  Eigen::Vector3d flat(heading.x(), heading.y(), 0);
  flat = flat.norm() > 1e-6 ? Eigen::Vector3d(flat.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d at(world.robot.chassis.position.x(), world.robot.chassis.position.y(), 0.2);
  chase_eye = at - 3.0 * flat + Eigen::Vector3d(0, 0, 1.8);
  view_proj = Perspective(60.0) * LookAt(chase_eye, at + 1.5 * flat);
}

void Renderer::Impl::MakeGrid() {
  const Eigen::Vector4d& b = config.bounds;
  const double span = std::max(b[2] - b[0], b[3] - b[1]) * 2 + 4;
  const double x0 = std::floor(0.5 * (b[0] + b[2]) - span), x1 = std::ceil(0.5 * (b[0] + b[2]) + span);
  const double y0 = std::floor(0.5 * (b[1] + b[3]) - span), y1 = std::ceil(0.5 * (b[1] + b[3]) + span);
  const auto add = [this](double x, double y) {
    grid.insert(grid.end(), {static_cast<float>(x), static_cast<float>(y), 0.005f, 0, 0, 1});
  };
  // 1 m lines, coarser (10, 100, ... m) when there would be more than 400 of them.
  double step = 1;
  while ((x1 - x0) / step > 400 || (y1 - y0) / step > 400) step *= 10;
  for (double x = std::floor(x0 / step) * step; x <= x1; x += step) { add(x, y0); add(x, y1); }
  for (double y = std::floor(y0 / step) * step; y <= y1; y += step) { add(x0, y); add(x1, y); }
}

void Renderer::Impl::Draw(const GpuMesh& m, const Mat4& model, const Eigen::Vector3f& colour,
                          bool lit) {
  const Mat4 mvp = view_proj * model;
  const Eigen::Matrix3f normal = model.topLeftCorner<3, 3>().inverse().transpose();
  glUniformMatrix4fv(u_mvp, 1, GL_FALSE, mvp.data());
  glUniformMatrix3fv(u_normal, 1, GL_FALSE, normal.data());
  glUniform3fv(u_colour, 1, colour.data());
  glUniform1i(u_lit, lit ? 1 : 0);
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
}

// Lines are in world coordinates and unlit.
void Renderer::Impl::SetLineUniforms(const Eigen::Vector3f& colour) {
  glUniformMatrix4fv(u_mvp, 1, GL_FALSE, view_proj.data());
  const Eigen::Matrix3f identity = Eigen::Matrix3f::Identity();
  glUniformMatrix3fv(u_normal, 1, GL_FALSE, identity.data());
  glUniform3fv(u_colour, 1, colour.data());
  glUniform1i(u_lit, 0);
}

void Renderer::Impl::DrawLines(const std::vector<float>& v, GLenum mode,
                               const Eigen::Vector3f& colour) {
  if (v.size() < 12) return;
  glBindVertexArray(lines_vao);
  glBindBuffer(GL_ARRAY_BUFFER, lines_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
               GL_STREAM_DRAW);
  SetLineUniforms(colour);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size() / 6));
}

Renderer::Renderer(const RenderConfig& config, const scene::Scene& scene, GlContext* context)
    : Renderer(config, scene, LoadMeshes(scene, {config.assets}), context) {}

Renderer::Renderer(const RenderConfig& config, const scene::Scene& scene, const MeshLibrary& meshes,
                   GlContext* context)
    : impl_(std::make_unique<Impl>()) {
  config::ThrowIfIssue("Renderer", config::ValidateImageSize(config.width, config.height));
  if (!config.bounds.allFinite() || !(config.bounds[2] > config.bounds[0] && config.bounds[3] > config.bounds[1]) ||
      (config.bounds.tail<2>() - config.bounds.head<2>()).maxCoeff() > config::kMaxViewSide) {
    throw std::invalid_argument("Renderer: bounds must be finite, at most config::kMaxViewSide wide, with xmax > xmin "
                                "and ymax > ymin");
  }
  Impl& m = *impl_;
  m.config = config;
  m.scene = scene;
  m.context = context;
  context->MakeCurrent();
  m.MakeProgram();
  m.MakeFramebuffers();
  m.MakeCamera();
  m.MakeGrid();
  m.chassis = Upload(meshes.chassis);
  m.wheel = Upload(meshes.wheel);
  m.person = Upload(meshes.person);
  m.box = Upload(meshes.box);
  m.goal = Upload(meshes.goal);
  m.sphere = Upload(meshes.sphere);
  m.chevron = Upload(meshes.chevron);
  m.chassis_custom = UploadIf(meshes.chassis_custom);
  m.wheel_custom = UploadIf(meshes.wheel_custom);
  for (const std::optional<Mesh>& mesh : meshes.obstacle_custom) m.obstacle_custom.push_back(UploadIf(mesh));
  glGenVertexArrays(1, &m.lines_vao);
  glGenBuffers(1, &m.lines_vbo);
  glBindVertexArray(m.lines_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.lines_vbo);
  SetVertexLayout();
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  Impl& m = *impl_;
  m.context->MakeCurrent();
  std::vector<GpuMesh*> meshes = {&m.chassis, &m.wheel, &m.person, &m.box, &m.goal, &m.sphere, &m.chevron,
                                   &m.chassis_custom, &m.wheel_custom};
  for (GpuMesh& g : m.obstacle_custom) meshes.push_back(&g);
  for (GpuMesh* g : meshes) {
    if (!g->vao) continue;
    glDeleteVertexArrays(1, &g->vao);
    glDeleteBuffers(1, &g->vbo);
    glDeleteBuffers(1, &g->ebo);
  }
  glDeleteVertexArrays(1, &m.lines_vao);
  glDeleteBuffers(1, &m.lines_vbo);
  for (TrailBuffer& t : m.trails) {
    glDeleteVertexArrays(1, &t.vao);
    glDeleteBuffers(1, &t.vbo);
  }
  glDeleteFramebuffers(1, &m.msaa_fbo);
  glDeleteFramebuffers(1, &m.resolve_fbo);
  glDeleteRenderbuffers(1, &m.msaa_colour);
  glDeleteRenderbuffers(1, &m.msaa_depth);
  glDeleteRenderbuffers(1, &m.resolve_colour);
  glDeleteProgram(m.program);
}

Eigen::Vector2d Renderer::Project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4f clip = impl_->view_proj * Eigen::Vector4f(
      static_cast<float>(world.x()), static_cast<float>(world.y()), static_cast<float>(world.z()), 1);
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();  // perspective divide
  return {(x + 1) * 0.5 * impl_->config.width, (1 - y) * 0.5 * impl_->config.height};
}

// The ground's colour (the clear colour from above), the sky's and the grid's.
constexpr float kGround[3] = {0.93f, 0.93f, 0.90f};
constexpr float kSky[3] = {0.80f, 0.88f, 0.96f};

void Renderer::Impl::BeginFrame(const WorldSnapshot& world) {
  context->MakeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glViewport(0, 0, config.width, config.height);
  glEnable(GL_DEPTH_TEST);
  if (config.camera == config::CameraMode::kChase) FollowRobot(world);
  // From above the ground fills the frame: clearing to its colour is the ground. The
  // perspective cameras see the horizon: sky, and a ground plane drawn to it.
  const float* clear = config.camera == config::CameraMode::kTopDown ? kGround : kSky;
  glClearColor(clear[0], clear[1], clear[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(program);
  const Eigen::Vector3f light = Eigen::Vector3f(0.4f, 0.3f, 1.0f).normalized();
  glUniform3fv(u_light, 1, light.data());
  glUniform1f(u_alpha, 1.0f);
}

void Renderer::Impl::DrawGround() {
  if (config.camera != config::CameraMode::kTopDown) {
    controllers::BodyPose ground;
    const Eigen::Vector4d& b = config.bounds;
    const double span = 4 * std::max(b[2] - b[0], b[3] - b[1]) + 40;
    ground.position = Eigen::Vector3d(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), -0.005);
    Draw(box, Model(ground, {span, span, 0.01}), {kGround[0], kGround[1], kGround[2]}, /*lit=*/false);
  }
  DrawLines(grid, GL_LINES, {0.78f, 0.78f, 0.76f});
}

// Uploads what `points` adds to what the buffer holds (all of it when they are not its
// continuation: another run, or an earlier frame), then draws the strip.
void Renderer::Impl::DrawTrail(TrailBuffer* b, const std::vector<Eigen::Vector2d>& points, float z,
                               const Eigen::Vector3f& colour) {
  if (!b->vao) {
    glGenVertexArrays(1, &b->vao);
    glGenBuffers(1, &b->vbo);
    glBindVertexArray(b->vao);
    glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
    SetVertexLayout();
  }
  glBindVertexArray(b->vao);
  glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
  const bool continues = b->count > 0 && points.size() >= b->count && points.front() == b->first &&
                         points[b->count - 1] == b->last;
  size_t from = continues ? b->count : 0;
  if (points.size() > b->capacity) {
    b->capacity = std::max({2 * b->capacity, points.size(), size_t{256}});
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(b->capacity * 6 * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
    from = 0;
  }
  std::vector<float> v;
  v.reserve((points.size() - from) * 6);
  for (size_t i = from; i < points.size(); ++i) {
    v.insert(v.end(), {static_cast<float>(points[i].x()), static_cast<float>(points[i].y()), z, 0, 0, 1});
  }
  if (!v.empty()) {
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(from * 6 * sizeof(float)),
                    static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data());
  }
  b->count = points.size();
  if (!points.empty()) {
    b->first = points.front();
    b->last = points.back();
  }
  if (b->count < 2) return;
  SetLineUniforms(colour);
  glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(b->count));
}

void Renderer::Impl::DrawTrails(const WorldSnapshot& world) {
  trails.resize(std::max(trails.size(), world.obstacle_trails.size() + 1));
  for (size_t j = 0; j < world.obstacle_trails.size(); ++j) {
    DrawTrail(&trails[j + 1], world.obstacle_trails[j], 0.008f, {0.55f, 0.55f, 0.55f});
  }
  DrawTrail(&trails[0], world.trail, 0.01f, {0.0f, 0.45f, 0.70f});
}

// What the controller was shown of each obstacle (sensing): its footprint's bounding
// circle on the ground at the measured centre, so that noise, latency and held
// measurements are seen beside the true body.
void Renderer::Impl::DrawGhosts(const WorldSnapshot& world) {
  constexpr int kSegments = 48;
  for (size_t j = 0; j < world.ghosts.size() && j < scene.obstacles.size(); ++j) {
    if (!world.ghosts[j]) continue;
    const double r = scene::FootprintRadius(scene.obstacles[j].shape);
    std::vector<float> v;
    for (int k = 0; k < kSegments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kSegments;
      const Eigen::Vector2d p = *world.ghosts[j] + r * Eigen::Vector2d(std::cos(a), std::sin(a));
      v.insert(v.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.012f, 0, 0, 1});
    }
    DrawLines(v, GL_LINE_LOOP, {0.80f, 0.20f, 0.60f});
  }
}

// Drawn last and over everything: the robot parked on the goal never hides the ring.
void Renderer::Impl::DrawGoal() {
  controllers::BodyPose pose;
  pose.position = Eigen::Vector3d(scene.goal.position.x(), scene.goal.position.y(), 0);
  const double ring = std::max(scene.goal.tolerance, 0.1);
  glDisable(GL_DEPTH_TEST);
  Draw(goal, Model(pose, {ring, ring, 1}), {0.0f, 0.62f, 0.45f});
  glEnable(GL_DEPTH_TEST);
}

// Whether obstacle i's bounding sphere meets the chase camera's line of sight to the
// robot's body centre.
bool Renderer::Impl::HidesRobot(const WorldSnapshot& world, size_t i) const {
  if (config.camera != config::CameraMode::kChase) return false;
  const scene::ShapeConfig& s = scene.obstacles[i].shape;
  const double radius = std::hypot(scene::FootprintRadius(s), 0.5 * scene::TopHeight(s));
  const Eigen::Vector3d a = chase_eye, b = world.robot.chassis.position, c = world.obstacles[i].position;
  const double along = std::clamp((c - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + along * (b - a) - c).norm() < radius && along < 1.0;
}

void Renderer::Impl::DrawObstacles(const WorldSnapshot& world, bool faded) {
  if (faded) {  // over the robot, seen through, not hiding what lies behind
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glUniform1f(u_alpha, 0.3f);
  }
  for (size_t i = 0; i < world.obstacles.size() && i < scene.obstacles.size(); ++i) {
    if (HidesRobot(world, i) != faded) continue;
    const scene::ShapeConfig& s = scene.obstacles[i].shape;
    controllers::BodyPose b = world.obstacles[i];
    const bool touching = i < world.touching.size() && world.touching[i];
    const Eigen::Vector3f colour = touching ? kContactRed : Eigen::Vector3f(0.84f, 0.37f, 0.0f);
    if (obstacle_custom[i].vao) {
      if (s.type == scene::ShapeType::kBox) {
        b.orientation = b.orientation * Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ());
      }
      Draw(obstacle_custom[i], Model(b, {1, 1, 1}), colour);
    } else if (s.type == scene::ShapeType::kBox) {
      b.orientation = b.orientation * Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ());
      Draw(box, Model(b, s.size), colour);
    } else if (s.type == scene::ShapeType::kSphere) {
      Draw(sphere, Model(b, {2 * s.radius, 2 * s.radius, 2 * s.radius}), colour);
    } else {
      Draw(person, Model(b, {2 * s.radius, 2 * s.radius, scene::TopHeight(s)}), colour);
    }
  }
  if (faded) {
    glUniform1f(u_alpha, 1.0f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
}

void Renderer::Impl::DrawRobot(const WorldSnapshot& world) {
  const scene::RobotConfig& r = scene.robot;
  const bool touching = std::find(world.touching.begin(), world.touching.end(), true) != world.touching.end();
  const Eigen::Vector3f body_colour = touching ? kContactRed : Eigen::Vector3f(0.0f, 0.45f, 0.70f);
  const Eigen::Vector3f tyre_colour(0.15f, 0.15f, 0.15f);
  if (chassis_custom.vao) {
    Draw(chassis_custom, Model(world.robot.chassis, {1, 1, 1}), body_colour);
  } else {
    Draw(chassis, Model(world.robot.chassis, {r.body.length, r.body.width, r.body.height}), body_colour);
  }
  // The heading as an arrowhead on the roof: white forwards, yellow driving backwards.
  controllers::BodyPose roof = world.robot.chassis;
  roof.position += roof.orientation * Eigen::Vector3d(0, 0, 0.5 * r.body.height + 0.002);
  const Eigen::Vector3f arrow = world.speed < -kReversing ? Eigen::Vector3f(0.94f, 0.89f, 0.26f) : Eigen::Vector3f(1, 1, 1);
  Draw(chevron, Model(roof, {0.6 * r.body.length, 0.7 * r.body.width, 1}), arrow, false);
  for (const controllers::BodyPose& w : world.robot.wheels) {
    if (wheel_custom.vao) {
      Draw(wheel_custom, Model(w, {1, 1, 1}), tyre_colour);
    } else {
      Draw(wheel, Model(w, {2 * r.wheel_radius, r.wheel_width, 2 * r.wheel_radius}), tyre_colour);
    }
  }
}

// Resolves the multisampled frame and reads it back, top row first.
Image Renderer::Impl::ReadFrame() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
  glBlitFramebuffer(0, 0, config.width, config.height, 0, 0, config.width, config.height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  Image img;
  img.width = config.width;
  img.height = config.height;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  std::vector<std::uint8_t> bottom_up(img.rgb.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, img.width, img.height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const size_t row = static_cast<size_t>(img.width) * 3;
  for (int y = 0; y < img.height; ++y) {
    std::copy_n(&bottom_up[(img.height - 1 - y) * row], row, &img.rgb[y * row]);
  }
  return img;
}

Image Renderer::Render(const WorldSnapshot& world) {
  Impl& m = *impl_;
  m.BeginFrame(world);
  m.DrawGround();
  m.DrawTrails(world);
  m.DrawGhosts(world);
  m.DrawObstacles(world, false);
  m.DrawRobot(world);
  m.DrawObstacles(world, true);
  m.DrawGoal();
  return m.ReadFrame();
}

}  // namespace testbed::render
