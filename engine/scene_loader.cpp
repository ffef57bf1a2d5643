// Reads a scene file (docs/scene-format.md) into a Scene. Parsing is strict: every map is
// checked for unknown and repeated keys, every value for type, finiteness and range, and
// the first problem is reported as a SceneError at the node that caused it.
#include "engine/scene_loader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "controllers/cost_shaping.h"

namespace testbed::engine {
namespace {

std::string FormatWhat(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key + ": " +
         message;
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string key,
                       std::string message)
    : std::runtime_error(FormatWhat(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(std::move(message)) {}

namespace {

using controllers::ControllerType;
using controllers::CostVariant;
using Keys = std::vector<std::string_view>;

// ---------------------------------------------------------------------------------------
// Text helpers for messages.

std::string Num(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// " (unit)" after "expected a number", or nothing for dimensionless values.
std::string InUnit(std::string_view unit) {
  return unit.empty() ? "" : " (" + std::string(unit) + ")";
}

std::string WithUnit(double v, std::string_view unit) {
  return unit.empty() ? Num(v) : Num(v) + " " + std::string(unit);
}

std::string Join(const Keys& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool Contains(const Keys& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Levenshtein distance (insert, delete, substitute), two rows.
size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// " (did you mean 'x'?)" when one allowed name is a plausible typo of `word`. Short words
// only match case-insensitively: one edit turns "x" into "y", which is no suggestion.
std::string DidYouMean(std::string_view word, const Keys& allowed) {
  const std::string lower = Lower(word);
  const size_t budget = lower.size() / 3;
  std::optional<std::string_view> best;
  size_t best_distance = budget + 1;
  for (std::string_view candidate : allowed) {
    const size_t d = EditDistance(lower, Lower(candidate));
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best ? " (did you mean '" + std::string(*best) + "'?)" : "";
}

bool IsQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

// What a node is, for "expected X, found Y".
std::string Describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence of " + std::to_string(n.size()) +
             (n.size() == 1 ? " element" : " elements");
    case YAML::NodeType::Scalar:
      return IsQuoted(n) ? "the quoted string \"" + n.Scalar() + "\"" : "'" + n.Scalar() + "'";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string Child(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string Indexed(const std::string& parent, size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// ---------------------------------------------------------------------------------------
// Error reporting: a node's place in the file plus its dotted key.

class Reporter {
 public:
  explicit Reporter(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // Marks are 0-based; a null mark (a node that has no place) is reported as 1:1.
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& key,
                         const std::string& message) const {
    const bool null = mark.is_null() || mark.line < 0 || mark.column < 0;
    throw SceneError(file_, null ? 1 : mark.line + 1, null ? 1 : mark.column + 1, key, message);
  }

 private:
  std::string file_;
};

// One value of the document: its node (Null when absent), dotted path, and the mark to
// blame. Empty values are blamed on their key: yaml-cpp marks them at the next line.
struct Field {
  const Reporter* reporter;
  std::string path;
  YAML::Node node;
  YAML::Mark mark;
  bool present;

  [[noreturn]] void Fail(const std::string& message) const {
    reporter->Fail(mark, path, message);
  }

  Field Element(size_t i) const {
    const YAML::Node element = node[i];
    return {reporter, Indexed(path, i), element, element.IsNull() ? mark : element.Mark(), true};
  }
};

// A map whose keys have been checked against the allowed list (no unknown, no repeated
// keys). An empty value or an absent map reads as an empty map.
class MapView {
 public:
  MapView(const Field& self, Keys allowed) : self_(self), allowed_(std::move(allowed)) {
    if (!self.node.IsNull() && !self.node.IsMap()) {
      self.Fail("expected a map of keys (" + Join(allowed_) + "), found " + Describe(self.node));
    }
    if (!self.node.IsMap()) return;
    for (auto it = self.node.begin(); it != self.node.end(); ++it) Add(it->first, it->second);
  }

  const std::string& path() const { return self_.path; }

  Field Get(std::string_view key) const {
    for (const Entry& e : entries_) {
      if (e.key != key) continue;
      const YAML::Mark mark = e.value.IsNull() ? e.key_node.Mark() : e.value.Mark();
      return {self_.reporter, Child(self_.path, key), e.value, mark, true};
    }
    return {self_.reporter, Child(self_.path, key), YAML::Node(), self_.mark, false};
  }

  // `hint` says what the key is for, so the message tells the reader what to add.
  Field Require(std::string_view key, std::string_view hint) const {
    Field f = Get(key);
    if (!f.present) {
      const std::string where = self_.path.empty() ? "the scene" : "'" + self_.path + "'";
      f.Fail("missing required key '" + std::string(key) + "' in " + where + " (" +
             std::string(hint) + ")");
    }
    return f;
  }

  // Rejects keys that are allowed in general but not for the chosen `kind` (e.g. a
  // velocity on a fixed obstacle), which would otherwise be silently ignored.
  void RestrictTo(const Keys& used, const std::string& kind) const {
    for (const Entry& e : entries_) {
      if (Contains(used, e.key)) continue;
      Keys others;
      for (std::string_view k : used) {
        if (k != "type") others.push_back(k);
      }
      self_.reporter->Fail(e.key_node.Mark(), Child(self_.path, e.key),
                           "'" + e.key + "' is not used by " + kind + " (it uses: " +
                               (others.empty() ? "nothing else" : Join(others)) + ")");
    }
  }

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };

  void Add(const YAML::Node& key_node, const YAML::Node& value) {
    if (!key_node.IsScalar()) {
      self_.reporter->Fail(key_node.Mark(), self_.path.empty() ? "<root>" : self_.path,
                           "map keys must be plain names, found " + Describe(key_node));
    }
    const std::string key = key_node.Scalar();
    if (!Contains(allowed_, key)) {
      const std::string suggestion = DidYouMean(key, allowed_);
      self_.reporter->Fail(key_node.Mark(), Child(self_.path, key),
                           "unknown key '" + key + "'" +
                               (suggestion.empty() ? "; allowed here: " + Join(allowed_)
                                                   : suggestion));
    }
    for (const Entry& e : entries_) {
      if (e.key != key) continue;
      self_.reporter->Fail(key_node.Mark(), Child(self_.path, key),
                           "duplicate key '" + key + "' (first given at line " +
                               std::to_string(e.key_node.Mark().line + 1) +
                               "); each key may appear once");
    }
    entries_.push_back({key, key_node, value});
  }

  Field self_;
  Keys allowed_;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------
// Scalars. yaml-cpp's own conversions accept too much (quoted numbers, yes/no as bools,
// .nan), so scalars are parsed here with YAML 1.2 core-schema rules.

enum class NumberStatus { kOk, kNotANumber, kNonFinite, kOutOfRange };

struct ParsedNumber {
  NumberStatus status;
  double value = 0.0;
};

ParsedNumber ParseNumber(std::string_view text) {
  std::string_view body = text;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);  // from_chars has no '+'
  if (body.empty() || body.front() == '+') return {NumberStatus::kNotANumber};
  std::string_view unsigned_body = body.front() == '-' ? body.substr(1) : body;
  const std::string word = Lower(unsigned_body);
  if (word == ".inf" || word == ".nan" || word == "inf" || word == "nan" || word == "infinity") {
    return {NumberStatus::kNonFinite};
  }
  double v = 0.0;
  const char* end = body.data() + body.size();
  const auto [ptr, ec] = std::from_chars(body.data(), end, v);
  if (ec == std::errc::result_out_of_range) return {NumberStatus::kOutOfRange};
  if (ec != std::errc() || ptr != end) return {NumberStatus::kNotANumber};
  if (!std::isfinite(v)) return {NumberStatus::kNonFinite};
  return {NumberStatus::kOk, v};
}

double ReadNumber(const Field& f, std::string_view unit) {
  const std::string expected = "expected a number" + InUnit(unit) + ", found ";
  if (!f.node.IsScalar()) f.Fail(expected + Describe(f.node));
  if (IsQuoted(f.node)) f.Fail(expected + Describe(f.node) + "; remove the quotes");
  const ParsedNumber p = ParseNumber(f.node.Scalar());
  switch (p.status) {
    case NumberStatus::kOk: return p.value;
    case NumberStatus::kNonFinite:
      f.Fail("expected a finite number" + InUnit(unit) + ", found '" + f.node.Scalar() + "'");
    case NumberStatus::kOutOfRange:
      f.Fail("'" + f.node.Scalar() + "' is outside the range of a double-precision number");
    case NumberStatus::kNotANumber: break;
  }
  f.Fail(expected + Describe(f.node));
}

long ReadInteger(const Field& f) {
  const std::string expected = "expected an integer, found ";
  if (!f.node.IsScalar()) f.Fail(expected + Describe(f.node));
  if (IsQuoted(f.node)) f.Fail(expected + Describe(f.node) + "; remove the quotes");
  std::string_view text = f.node.Scalar();
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc() && ptr == end && !text.empty()) return v;
  if (ec == std::errc::result_out_of_range) f.Fail("'" + f.node.Scalar() + "' is too large");
  f.Fail(expected + Describe(f.node));
}

bool ReadBool(const Field& f) {
  if (f.node.IsScalar() && !IsQuoted(f.node)) {
    const std::string word = Lower(f.node.Scalar());
    if (word == "true") return true;
    if (word == "false") return false;
    if (word == "yes" || word == "no" || word == "on" || word == "off" || word == "y" ||
        word == "n") {
      f.Fail("expected a boolean (true or false), found '" + f.node.Scalar() +
             "'; YAML 1.1 spellings such as yes/no/on/off are not accepted");
    }
  }
  f.Fail("expected a boolean (true or false), found " + Describe(f.node));
}

std::string ReadString(const Field& f) {
  if (!f.node.IsScalar()) f.Fail("expected a string, found " + Describe(f.node));
  return f.node.Scalar();
}

// ---------------------------------------------------------------------------------------
// Enumerations: the spellings come from the project's ToString functions.

std::string_view Name(PlantType t) { return ToString(t); }
std::string_view Name(DriveType t) { return ToString(t); }
std::string_view Name(FrameOutput t) { return ToString(t); }
std::string_view Name(CameraMode t) { return ToString(t); }
std::string_view Name(MotionType t) { return ToString(t); }
std::string_view Name(ControllerType t) { return controllers::ToString(t); }
std::string_view Name(CostVariant v) { return controllers::ToString(v); }
std::string_view Name(ShapeType t) {
  switch (t) {
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kBox: return "box";
    case ShapeType::kSphere: return "sphere";
  }
  return "?";
}

template <typename E>
E ReadEnum(const Field& f, std::string_view what, std::initializer_list<E> values) {
  Keys names;
  for (E v : values) names.push_back(Name(v));
  if (!f.node.IsScalar()) {
    f.Fail("expected a " + std::string(what) + " (one of: " + Join(names) + "), found " +
           Describe(f.node));
  }
  const std::string text = f.node.Scalar();
  for (E v : values) {
    if (Name(v) == text) return v;
  }
  f.Fail("unknown " + std::string(what) + " '" + text + "'; expected one of: " + Join(names) +
         DidYouMean(text, names));
}

// ---------------------------------------------------------------------------------------
// Numbers with ranges, and fixed-length vectors.

enum class Bound { kAny, kPositive, kNonNegative };

void CheckBound(const Field& f, double v, Bound bound, std::string_view unit) {
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  if (bound == Bound::kPositive && !(v > 0.0)) {
    f.Fail("must be > 0" + u + ", found " + WithUnit(v, unit));
  }
  if (bound == Bound::kNonNegative && !(v >= 0.0)) {
    f.Fail("must be >= 0" + u + ", found " + WithUnit(v, unit));
  }
}

double ReadBounded(const Field& f, std::string_view unit, Bound bound) {
  const double v = ReadNumber(f, unit);
  CheckBound(f, v, bound, unit);
  return v;
}

// Overwrites *out when the key is present; returns whether it was.
bool ReadOptional(const MapView& m, std::string_view key, std::string_view unit, Bound bound,
                  double* out) {
  const Field f = m.Get(key);
  if (f.present) *out = ReadBounded(f, unit, bound);
  return f.present;
}

template <int N>
Eigen::Matrix<double, N, 1> ReadVector(const Field& f, std::string_view shape,
                                       std::string_view unit, Bound bound = Bound::kAny) {
  if (!f.node.IsSequence() || f.node.size() != static_cast<size_t>(N)) {
    f.Fail("expected a sequence of " + std::to_string(N) + " numbers " + std::string(shape) +
           InUnit(unit) + ", found " + Describe(f.node));
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = ReadBounded(f.Element(i), unit, bound);
  return v;
}

int ReadPositiveInt(const Field& f) {
  const long v = ReadInteger(f);
  if (v <= 0 || v > std::numeric_limits<int>::max()) {
    f.Fail("must be a positive integer, found " + std::to_string(v));
  }
  return static_cast<int>(v);
}

// ---------------------------------------------------------------------------------------
// Sections of the scene, each a small reader of one map.

// A mesh file for rendering, relative to the scene file's folder unless absolute. It must
// be a readable, non-empty regular file; whether assimp can parse it is checked when the
// run is rendered (engine/ does not load meshes).
std::string ReadMeshPath(const Field& f) {
  const std::string text = ReadString(f);
  if (text.empty()) f.Fail("expected a mesh file name, found an empty string");
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(f.reporter->file()).parent_path() / p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) f.Fail("mesh file '" + p.string() + "' does not exist");
  std::ifstream in(p, std::ios::binary);
  if (!in || in.peek() == std::ifstream::traits_type::eof()) {
    f.Fail("mesh file '" + p.string() + "' cannot be read or is empty");
  }
  return p.string();
}

void ReadBody(const MapView& m, RobotConfig* robot) {
  ReadOptional(m, "length", "m", Bound::kPositive, &robot->body_length);
  ReadOptional(m, "width", "m", Bound::kPositive, &robot->body_width);
  ReadOptional(m, "height", "m", Bound::kPositive, &robot->body_height);
  ReadOptional(m, "rear_overhang", "m", Bound::kNonNegative, &robot->body_rear_overhang);
  if (robot->body_rear_overhang >= robot->body_length) {
    const Field f = m.Get(m.Get("rear_overhang").present ? "rear_overhang" : "length");
    f.Fail("rear_overhang = " + WithUnit(robot->body_rear_overhang, "m") +
           " must be shorter than the body length " + WithUnit(robot->body_length, "m"));
  }
}

// Wheels that cannot exist: front and rear wheels overlapping, left and right wheels
// overlapping, a tyre wider than its diameter, wheels larger than the body.
void CheckWheelGeometry(const MapView& m, const RobotConfig& r) {
  const auto blame = [&m](std::string_view key, std::string_view fallback) {
    return m.Get(key).present ? m.Get(key) : m.Get(fallback);
  };
  if (!(2 * r.wheel_radius < r.wheelbase)) {
    blame("wheel_radius", "wheelbase")
        .Fail("wheel diameter " + WithUnit(2 * r.wheel_radius, "m") +
              " must be shorter than the wheelbase " + WithUnit(r.wheelbase, "m") +
              " (front and rear wheels would overlap)");
  }
  if (!(r.wheel_width < r.track)) {
    blame("wheel_width", "track")
        .Fail("wheel_width = " + WithUnit(r.wheel_width, "m") + " must be narrower than the track " +
              WithUnit(r.track, "m") + " (left and right wheels would overlap)");
  }
  if (!(r.wheel_width < 2 * r.wheel_radius)) {
    blame("wheel_width", "wheel_radius")
        .Fail("wheel_width = " + WithUnit(r.wheel_width, "m") +
              " must be less than the wheel diameter " + WithUnit(2 * r.wheel_radius, "m"));
  }
  if (!(0.5 * r.track * std::tan(r.max_steer) < r.wheelbase)) {
    blame("max_steer", "track")
        .Fail("max_steer = " + WithUnit(r.max_steer, "rad") +
              " turns the inner front wheel past 90 degrees: track/2 * tan(max_steer) must be "
              "less than the wheelbase " + WithUnit(r.wheelbase, "m"));
  }
  if (!(2 * r.wheel_radius < r.body_length)) {
    blame("wheel_radius", "body")
        .Fail("wheel_radius = " + WithUnit(r.wheel_radius, "m") +
              " is larger than the body: the diameter must be shorter than body.length " +
              WithUnit(r.body_length, "m"));
  }
}

RobotConfig ReadRobot(const Field& field) {
  const MapView m(field, {"wheelbase", "track", "wheel_radius", "wheel_width", "mass",
                          "max_steer", "max_speed", "max_accel", "max_steer_rate",
                          "saturate_inputs", "body", "chassis_mesh", "wheel_mesh"});
  RobotConfig robot;
  ReadOptional(m, "wheelbase", "m", Bound::kPositive, &robot.wheelbase);
  ReadOptional(m, "track", "m", Bound::kPositive, &robot.track);
  ReadOptional(m, "wheel_radius", "m", Bound::kPositive, &robot.wheel_radius);
  ReadOptional(m, "wheel_width", "m", Bound::kPositive, &robot.wheel_width);
  ReadOptional(m, "mass", "kg", Bound::kPositive, &robot.mass);
  if (ReadOptional(m, "max_steer", "rad", Bound::kPositive, &robot.max_steer) &&
      robot.max_steer >= std::numbers::pi / 2) {
    m.Get("max_steer").Fail("must be < pi/2 rad (tan phi is singular there), found " +
                            WithUnit(robot.max_steer, "rad"));
  }
  ReadOptional(m, "max_speed", "m/s", Bound::kPositive, &robot.max_speed);
  ReadOptional(m, "max_accel", "m/s^2", Bound::kPositive, &robot.max_accel);
  ReadOptional(m, "max_steer_rate", "rad/s", Bound::kPositive, &robot.max_steer_rate);
  if (const Field f = m.Get("saturate_inputs"); f.present) robot.saturate_inputs = ReadBool(f);
  ReadBody(MapView(m.Get("body"), {"length", "width", "height", "rear_overhang"}), &robot);
  CheckWheelGeometry(m, robot);
  if (const Field f = m.Get("chassis_mesh"); f.present) robot.chassis_mesh = ReadMeshPath(f);
  if (const Field f = m.Get("wheel_mesh"); f.present) robot.wheel_mesh = ReadMeshPath(f);
  return robot;
}

DynamicsConfig ReadDynamics(const Field& field, const RobotConfig& robot, PlantType plant) {
  const MapView m(field, {"gravity", "wheel_mass", "ground_friction", "wheel_friction", "drive",
                          "max_wheel_torque", "speed_gain", "steer_rate", "steer_torque",
                          "solver_iterations"});
  DynamicsConfig d;
  ReadOptional(m, "gravity", "m/s^2", Bound::kPositive, &d.gravity);
  ReadOptional(m, "wheel_mass", "kg", Bound::kPositive, &d.wheel_mass);
  ReadOptional(m, "ground_friction", "", Bound::kNonNegative, &d.ground_friction);
  ReadOptional(m, "wheel_friction", "", Bound::kNonNegative, &d.wheel_friction);
  if (const Field f = m.Get("drive"); f.present) {
    d.drive = ReadEnum(f, "drive", {DriveType::kRear, DriveType::kFront, DriveType::kAll});
  }
  ReadOptional(m, "max_wheel_torque", "N*m", Bound::kPositive, &d.max_wheel_torque);
  ReadOptional(m, "speed_gain", "1/s", Bound::kNonNegative, &d.speed_gain);
  ReadOptional(m, "steer_rate", "rad/s", Bound::kPositive, &d.steer_rate);
  ReadOptional(m, "steer_torque", "N*m", Bound::kPositive, &d.steer_torque);
  if (const Field f = m.Get("solver_iterations"); f.present) d.solver_iterations = ReadPositiveInt(f);
  // Only the dynamic plant has wheel bodies (a --plant dynamic override is checked when
  // the plant is built).
  if (plant == PlantType::kDynamic && !(4 * d.wheel_mass < robot.mass)) {
    const Field f = m.Get("wheel_mass");
    (f.present ? f : field)
        .Fail("four wheels of " + WithUnit(d.wheel_mass, "kg") + " weigh " +
              WithUnit(4 * d.wheel_mass, "kg") + ", not less than robot.mass " +
              WithUnit(robot.mass, "kg") + " (the chassis would have no mass)");
  }
  return d;
}

controllers::StateVector ReadStart(const Field& field, const RobotConfig& robot) {
  const MapView m(field, {"x", "y", "theta", "v", "phi"});
  controllers::StateVector s = controllers::StateVector::Zero();
  s[controllers::kX] = ReadNumber(m.Require("x", "initial x of the rear-axle midpoint, m"), "m");
  s[controllers::kY] = ReadNumber(m.Require("y", "initial y of the rear-axle midpoint, m"), "m");
  ReadOptional(m, "theta", "rad", Bound::kAny, &s[controllers::kTheta]);
  ReadOptional(m, "v", "m/s", Bound::kAny, &s[controllers::kV]);
  if (ReadOptional(m, "phi", "rad", Bound::kAny, &s[controllers::kPhi]) &&
      std::abs(s[controllers::kPhi]) > robot.max_steer) {
    m.Get("phi").Fail("|phi| = " + WithUnit(std::abs(s[controllers::kPhi]), "rad") +
                      " exceeds the steering limit robot.max_steer = " +
                      WithUnit(robot.max_steer, "rad"));
  }
  return s;
}

GoalConfig ReadGoal(const Field& field) {
  const MapView m(field, {"x", "y", "tolerance"});
  GoalConfig goal;
  goal.position.x() = ReadNumber(m.Require("x", "goal x, m"), "m");
  goal.position.y() = ReadNumber(m.Require("y", "goal y, m"), "m");
  ReadOptional(m, "tolerance", "m", Bound::kPositive, &goal.tolerance);
  return goal;
}

Keys ShapeKeys(ShapeType type) {
  switch (type) {
    case ShapeType::kCylinder: return {"type", "radius", "height", "mesh"};
    case ShapeType::kBox: return {"type", "size", "yaw", "mesh"};
    case ShapeType::kSphere: return {"type", "radius", "mesh"};
  }
  return {};
}

ShapeConfig ReadShape(const Field& field) {
  const MapView m(field, {"type", "radius", "height", "size", "yaw", "mesh"});
  ShapeConfig shape;
  if (const Field f = m.Get("type"); f.present) {
    shape.type = ReadEnum(f, "shape type", {ShapeType::kCylinder, ShapeType::kBox,
                                            ShapeType::kSphere});
  }
  m.RestrictTo(ShapeKeys(shape.type), "shape type '" + std::string(Name(shape.type)) + "'");
  ReadOptional(m, "radius", "m", Bound::kPositive, &shape.radius);
  ReadOptional(m, "height", "m", Bound::kPositive, &shape.height);
  ReadOptional(m, "yaw", "rad", Bound::kAny, &shape.yaw);
  if (const Field f = m.Get("size"); f.present) {
    shape.size = ReadVector<3>(f, "[sx, sy, sz]", "m", Bound::kPositive);
  }
  if (const Field f = m.Get("mesh"); f.present) shape.mesh = ReadMeshPath(f);
  return shape;
}

Keys MotionKeys(MotionType type) {
  switch (type) {
    case MotionType::kFixed: return {"type", "start"};
    case MotionType::kConstantVelocity: return {"type", "start", "velocity"};
    case MotionType::kConstantAcceleration:
      return {"type", "start", "velocity", "acceleration"};
    case MotionType::kCircular:
      return {"type", "start", "centre", "angular_rate", "angular_acceleration"};
    case MotionType::kWaypoints: return {"type", "start", "waypoints", "speed", "loop"};
  }
  return {};
}

std::vector<Eigen::Vector2d> ReadWaypoints(const Field& f, const Eigen::Vector2d& start) {
  if (!f.node.IsSequence() || f.node.size() == 0) {
    f.Fail("expected a sequence of at least one [x, y] point (m), found " + Describe(f.node));
  }
  std::vector<Eigen::Vector2d> points;
  double length = 0.0;
  Eigen::Vector2d previous = start;
  for (size_t i = 0; i < f.node.size(); ++i) {
    points.push_back(ReadVector<2>(f.Element(i), "[x, y]", "m"));
    length += (points.back() - previous).norm();
    previous = points.back();
  }
  // A path of zero length has no duration to traverse at any speed.
  if (length == 0.0) f.Fail("the path from start through all waypoints has zero length");
  return points;
}

MotionConfig ReadMotion(const Field& field) {
  const MapView m(field, {"type", "start", "velocity", "acceleration", "centre",
                          "angular_rate", "angular_acceleration", "waypoints", "speed",
                          "loop"});
  MotionConfig motion;
  motion.type = ReadEnum(m.Require("type", "one of fixed, constant_velocity, "
                                           "constant_acceleration, circular, waypoints"),
                         "motion type",
                         {MotionType::kFixed, MotionType::kConstantVelocity,
                          MotionType::kConstantAcceleration, MotionType::kCircular,
                          MotionType::kWaypoints});
  const std::string type_name(Name(motion.type));
  m.RestrictTo(MotionKeys(motion.type), "motion type '" + type_name + "'");
  motion.start = ReadVector<2>(m.Require("start", "[x, y] position at t = 0, m"), "[x, y]", "m");

  switch (motion.type) {
    case MotionType::kFixed: break;
    case MotionType::kConstantVelocity:
      motion.velocity = ReadVector<2>(m.Require("velocity", "[vx, vy], m/s"), "[vx, vy]", "m/s");
      break;
    case MotionType::kConstantAcceleration:
      if (const Field f = m.Get("velocity"); f.present) {
        motion.velocity = ReadVector<2>(f, "[vx, vy]", "m/s");
      }
      motion.acceleration =
          ReadVector<2>(m.Require("acceleration", "[ax, ay], m/s^2"), "[ax, ay]", "m/s^2");
      break;
    case MotionType::kCircular: {
      const Field centre = m.Require("centre", "[cx, cy] of the circle, m");
      motion.centre = ReadVector<2>(centre, "[cx, cy]", "m");
      if ((motion.start - motion.centre).norm() == 0.0) {
        centre.Fail("centre coincides with start, so the circle has radius 0; the radius is "
                    "|start - centre| (m)");
      }
      motion.angular_rate = ReadNumber(
          m.Require("angular_rate", "rad/s at t = 0, counter-clockwise positive"), "rad/s");
      ReadOptional(m, "angular_acceleration", "rad/s^2", Bound::kAny,
                   &motion.angular_acceleration);
      break;
    }
    case MotionType::kWaypoints:
      motion.waypoints =
          ReadWaypoints(m.Require("waypoints", "[[x, y], ...] after start, m"), motion.start);
      motion.speed = ReadBounded(m.Require("speed", "constant path speed, m/s"), "m/s",
                                 Bound::kPositive);
      if (const Field f = m.Get("loop"); f.present) motion.loop = ReadBool(f);
      break;
  }
  return motion;
}

// An obstacle plus the `name` field it came from (absent when the name is the default).
struct ReadObstacleResult {
  ObstacleConfig config;
  std::optional<Field> name_field;
};

std::string ReadName(const Field& f) {
  const std::string name = ReadString(f);
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return std::isalnum(c) || c == '_' || c == '.' || c == '-';
  });
  if (!ok) {
    f.Fail("name '" + name + "' must be non-empty and use only letters, digits, '_', '.' "
           "and '-' (it becomes part of output file and column names)");
  }
  return name;
}

ReadObstacleResult ReadObstacle(const Field& field, size_t index) {
  const MapView m(field, {"name", "shape", "motion", "mass"});
  ReadObstacleResult out;
  out.config.name = "obstacle" + std::to_string(index + 1);
  if (const Field f = m.Get("name"); f.present) {
    out.config.name = ReadName(f);  // it names trajectory.csv columns
    out.name_field = f;
  }
  out.config.shape = ReadShape(m.Get("shape"));
  out.config.motion =
      ReadMotion(m.Require("motion", "how the obstacle moves, e.g. {type: fixed, start: [x, y]}"));
  if (ReadOptional(m, "mass", "kg", Bound::kPositive, &out.config.mass)) {
    const MotionType type = out.config.motion.type;
    if (type != MotionType::kFixed && type != MotionType::kConstantVelocity) {
      m.Get("mass").Fail("a free body (mass given) takes only its start and initial velocity "
                         "from its motion, so the motion must be fixed or constant_velocity, "
                         "found " + std::string(ToString(type)));
    }
  }
  return out;
}

std::vector<ObstacleConfig> ReadObstacles(const Field& f) {
  if (f.node.IsNull()) return {};
  if (!f.node.IsSequence()) f.Fail("expected a sequence of obstacles, found " + Describe(f.node));
  std::vector<ObstacleConfig> obstacles;
  for (size_t i = 0; i < f.node.size(); ++i) {
    const Field element = f.Element(i);
    if (!element.node.IsMap() && !element.node.IsNull()) {
      element.Fail("expected an obstacle (a map with name, shape, motion, mass), found " +
                   Describe(element.node));
    }
    ReadObstacleResult ob = ReadObstacle(element, i);
    for (size_t j = 0; j < obstacles.size(); ++j) {
      if (obstacles[j].name != ob.config.name) continue;
      const std::string other = Indexed(f.path, j);
      if (ob.name_field) {
        ob.name_field->Fail("duplicate obstacle name '" + ob.config.name + "' (already used by " +
                            other + "); names must be unique");
      }
      element.Fail("this obstacle has no name and its default name '" + ob.config.name +
                   "' is already used by " + other + "; names must be unique");
    }
    obstacles.push_back(std::move(ob.config));
  }
  return obstacles;
}

void ReadApf(const MapView& m, CostVariant cost, controllers::CostParams* p) {
  ReadOptional(m, "w", "", Bound::kPositive, &p->w);
  ReadOptional(m, "s", "", Bound::kNonNegative, &p->s);
  if (ReadOptional(m, "r_ob", "m", Bound::kNonNegative, &p->r_ob) &&
      cost == CostVariant::kMohammadi2016 && p->r_ob == 0.0) {
    m.Get("r_ob").Fail("must be > 0 m for cost mohammadi2016 (it divides by r_ob + d, and "
                       "d = 0 at an obstacle centre), found 0 m");
  }
  ReadOptional(m, "m", "", Bound::kNonNegative, &p->m);
  ReadOptional(m, "z", "", Bound::kPositive, &p->z);
  ReadOptional(m, "offset", "m^z", Bound::kPositive, &p->rostami_offset);
}

Eigen::Vector3d ReadAlpha(const Field& f) {
  const Eigen::Vector3d alpha = ReadVector<3>(f, "[alpha1, alpha2, alpha3]", "");
  if (alpha[0] == alpha[1]) {
    f.Fail("alpha1 = alpha2 = " + Num(alpha[0]) +
           " makes the SDC pair (A, B) uncontrollable; choose alpha1 != alpha2");
  }
  if (alpha[2] == 0.0) {
    f.Element(2).Fail("alpha3 = 0 makes the SDC pair (A, B) uncontrollable (the heading "
                      "loses its steering input); choose alpha3 != 0");
  }
  return alpha;
}

controllers::WorkingPoint ReadWorkingPoint(const Field& field) {
  const MapView m(field, {"theta", "v", "phi"});
  controllers::WorkingPoint wp;
  ReadOptional(m, "theta", "rad", Bound::kAny, &wp.theta);
  ReadOptional(m, "v", "m/s", Bound::kAny, &wp.v);
  if (ReadOptional(m, "phi", "rad", Bound::kAny, &wp.phi) &&
      std::abs(wp.phi) >= std::numbers::pi / 2) {
    m.Get("phi").Fail("|phi| must be < pi/2 rad (tan phi is singular there), found " +
                      WithUnit(wp.phi, "rad"));
  }
  return wp;
}

math::CareOptions ReadRiccati(const Field& field) {
  const MapView m(field, {"residual_tolerance", "stability_margin", "max_newton_iterations",
                          "max_sign_iterations"});
  math::CareOptions care;
  ReadOptional(m, "residual_tolerance", "", Bound::kPositive, &care.residual_tolerance);
  ReadOptional(m, "stability_margin", "", Bound::kPositive, &care.stability_margin);
  if (const Field f = m.Get("max_newton_iterations"); f.present) {
    care.max_newton_iterations = ReadPositiveInt(f);
  }
  if (const Field f = m.Get("max_sign_iterations"); f.present) {
    care.max_sign_iterations = ReadPositiveInt(f);
  }
  return care;
}

controllers::ControllerConfig ReadController(const Field& field, const RobotConfig& robot) {
  const MapView m(field, {"type", "cost", "Q", "R", "alpha", "epsilon", "v_floor", "apf",
                          "working_point", "riccati"});
  controllers::ControllerConfig c;
  if (const Field f = m.Get("type"); f.present) {
    c.type = ReadEnum(f, "controller type", {ControllerType::kSdre, ControllerType::kLqr});
  }
  if (const Field f = m.Get("cost"); f.present) {
    c.cost = ReadEnum(f, "cost variant",
                      {CostVariant::kPpf, CostVariant::kMohammadi2016, CostVariant::kRostami2018,
                       CostVariant::kNone});
  }
  // Variant defaults first (w = 1000 for mohammadi2016), then the scene's overrides.
  c.cost_params = controllers::DefaultCostParams(c.cost);
  if (const Field f = m.Get("Q"); f.present) {
    c.cost_params.q_base =
        ReadVector<5>(f, "[Qx, Qy, Qtheta, Qv, Qphi]", "", Bound::kNonNegative);
  }
  if (const Field f = m.Get("R"); f.present) {
    // Not ReadVector: a non-positive entry deserves the positive-definite explanation.
    if (!f.node.IsSequence() || f.node.size() != 2) {
      f.Fail("expected a sequence of 2 numbers [Ra, Romega], found " + Describe(f.node));
    }
    for (int i = 0; i < 2; ++i) {
      const Field e = f.Element(i);
      c.r_diag[i] = ReadNumber(e, "");
      if (!(c.r_diag[i] > 0.0)) {
        e.Fail("R must be positive definite: each diagonal entry must be > 0, found " +
               Num(c.r_diag[i]));
      }
    }
  }
  ReadOptional(m, "epsilon", "m^2", Bound::kPositive, &c.cost_params.epsilon);
  ReadApf(MapView(m.Get("apf"), {"w", "s", "r_ob", "m", "z", "offset"}), c.cost,
          &c.cost_params);
  c.sdc.wheelbase = robot.wheelbase;
  if (const Field f = m.Get("alpha"); f.present) c.sdc.alpha = ReadAlpha(f);
  ReadOptional(m, "v_floor", "m/s", Bound::kPositive, &c.sdc.v_floor);
  c.working_point = ReadWorkingPoint(m.Get("working_point"));
  c.care = ReadRiccati(m.Get("riccati"));
  return c;
}

RenderOutputConfig ReadRender(const Field& field) {
  const MapView m(field, {"enabled", "width", "height", "fps", "frames", "every", "video", "camera",
                          "eye", "target", "overlay"});
  RenderOutputConfig r;
  if (const Field f = m.Get("enabled"); f.present) r.enabled = ReadBool(f);
  for (const auto& [key, value] : {std::pair{"width", &r.width}, {"height", &r.height}}) {
    if (const Field f = m.Get(key); f.present) {
      *value = ReadPositiveInt(f);
      if (*value < 16 || *value > 8192) f.Fail("must lie in 16..8192 pixels, found " + std::to_string(*value));
      if (*value % 2 != 0) f.Fail("must be even (H.264 with yuv420p), found " + std::to_string(*value));
    }
  }
  if (ReadOptional(m, "fps", "1/s", Bound::kPositive, &r.fps) && r.fps > 240) {
    m.Get("fps").Fail("must be <= 240 frames per second, found " + Num(r.fps));
  }
  if (const Field f = m.Get("frames"); f.present) {
    r.frames = ReadEnum(f, "frames choice",
                        {FrameOutput::kNone, FrameOutput::kAll, FrameOutput::kEvery, FrameOutput::kLast});
  }
  if (const Field f = m.Get("every"); f.present) r.every = ReadPositiveInt(f);
  if (const Field f = m.Get("video"); f.present) r.video = ReadBool(f);
  if (const Field f = m.Get("overlay"); f.present) r.overlay = ReadBool(f);
  if (const Field f = m.Get("camera"); f.present) {
    r.camera = ReadEnum(f, "camera", {CameraMode::kTopDown, CameraMode::kChase, CameraMode::kPerspective});
  }
  const Field eye = m.Get("eye"), target = m.Get("target");
  if ((eye.present || target.present) && r.camera != CameraMode::kPerspective) {
    (eye.present ? eye : target).Fail("only used with camera: perspective");
  }
  if (eye.present) r.eye = ReadVector<3>(eye, "[x, y, z]", "m");
  if (target.present) r.target = ReadVector<3>(target, "[x, y, z]", "m");
  if (eye.present != target.present) (eye.present ? eye : target).Fail("eye and target go together");
  if (r.eye && (*r.eye - *r.target).norm() < 1e-6) eye.Fail("eye must differ from target");
  return r;
}

OutputConfig ReadOutput(const Field& field) {
  const MapView m(field, {"trajectory", "plots", "render"});
  OutputConfig out;
  if (const Field f = m.Get("trajectory"); f.present) out.trajectory = ReadBool(f);
  if (const Field f = m.Get("plots"); f.present) out.plots = ReadBool(f);
  out.render = ReadRender(m.Get("render"));
  return out;
}

ExpectConfig ReadExpect(const Field& field) {
  const MapView m(field, {"collision", "reach_within", "min_clearance_above",
                          "final_error_below", "max_riccati_failures", "admissible"});
  ExpectConfig e;
  if (const Field f = m.Get("collision"); f.present) e.collision = ReadBool(f);
  if (const Field f = m.Get("reach_within"); f.present) {
    e.reach_within = ReadBounded(f, "s", Bound::kPositive);
  }
  if (const Field f = m.Get("min_clearance_above"); f.present) {
    e.min_clearance_above = ReadBounded(f, "m", Bound::kAny);
  }
  if (const Field f = m.Get("final_error_below"); f.present) {
    e.final_error_below = ReadBounded(f, "m", Bound::kNonNegative);
  }
  if (const Field f = m.Get("max_riccati_failures"); f.present) {
    const long v = ReadInteger(f);
    if (v < 0) f.Fail("must be an integer >= 0, found " + std::to_string(v));
    e.max_riccati_failures = v;
  }
  if (const Field f = m.Get("admissible"); f.present) e.admissible = ReadBool(f);
  return e;
}

// control_period must be a whole number of physics steps (relative tolerance 1e-9).
void CheckTiming(const MapView& m, const Scene& s) {
  const Field cp = m.Get("control_period");
  const Field blame = cp.present ? cp : m.Get("dt");
  const std::string period = "control_period = " + WithUnit(s.control_period, "s") +
                             (cp.present ? "" : " (default)");
  if (s.control_period < s.dt * (1.0 - 1e-9)) {
    blame.Fail(period + " is shorter than dt = " + WithUnit(s.dt, "s") +
               "; it must be a whole multiple of dt");
  }
  const double ratio = s.control_period / s.dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    blame.Fail(period + " is not a whole multiple of dt = " + WithUnit(s.dt, "s") +
               " (ratio " + Num(ratio) + ")");
  }
}

Scene ReadScene(const Reporter& reporter, const YAML::Node& root) {
  const Field root_field{&reporter, "", root, root.Mark(), true};
  const MapView m(root_field, {"name", "description", "duration", "dt", "control_period",
                               "stop_on_collision", "plant", "robot", "dynamics", "start", "goal",
                               "obstacles", "controller", "output", "expect"});
  Scene s;
  s.name = ReadName(m.Require("name", "a short identifier used in output names"));
  if (const Field f = m.Get("description"); f.present) s.description = ReadString(f);
  ReadOptional(m, "duration", "s", Bound::kPositive, &s.duration);
  ReadOptional(m, "dt", "s", Bound::kPositive, &s.dt);
  ReadOptional(m, "control_period", "s", Bound::kPositive, &s.control_period);
  CheckTiming(m, s);
  if (const Field f = m.Get("stop_on_collision"); f.present) s.stop_on_collision = ReadBool(f);
  if (const Field f = m.Get("plant"); f.present) {
    s.plant = ReadEnum(f, "plant", {PlantType::kKinematic, PlantType::kDynamic});
  }
  s.robot = ReadRobot(m.Get("robot"));
  s.dynamics = ReadDynamics(m.Get("dynamics"), s.robot, s.plant);
  s.start = ReadStart(m.Require("start", "initial state {x, y, theta, v, phi}"), s.robot);
  s.goal = ReadGoal(m.Require("goal", "goal point {x, y, tolerance}"));
  s.obstacles = ReadObstacles(m.Get("obstacles"));
  s.controller = ReadController(m.Get("controller"), s.robot);
  s.output = ReadOutput(m.Get("output"));
  s.expect = ReadExpect(m.Get("expect"));
  return s;
}

std::string Fnv1a64Hex(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) hex[static_cast<size_t>(i)] = kDigits[h & 0xF];
  return hex;
}

// Records where a document starts; the other parser events are of no interest.
class DocumentStartRecorder : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> start;

  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

struct DocumentStarts {
  std::optional<YAML::Mark> first;
  std::optional<YAML::Mark> second;
};

// Start marks of the first two documents. Not YAML::LoadAll: in yaml-cpp 0.7 it loops
// forever, allocating, on a stray top-level ',' (the parser never consumes the token and
// reports an endless series of null documents). Such a "second document" starts where
// the first one did, which is how ParseDocument recognises it.
DocumentStarts ScanDocuments(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  DocumentStartRecorder first;
  if (!parser.HandleNextDocument(first)) return starts;
  starts.first = first.start;
  DocumentStartRecorder second;
  if (parser.HandleNextDocument(second)) starts.second = second.start;
  return starts;
}

// The one document of the file; errors for syntax, emptiness and extra documents.
YAML::Node ParseDocument(const Reporter& reporter, const std::string& text) {
  YAML::Node root;
  DocumentStarts starts;
  try {
    root = YAML::Load(text);
    starts = ScanDocuments(text);
  } catch (const YAML::Exception& e) {
    reporter.Fail(e.mark, "<yaml>", "YAML syntax error: " + e.msg);
  }
  if (starts.first && starts.second && starts.second->pos == starts.first->pos) {
    const auto pos = static_cast<size_t>(std::max(starts.first->pos, 0));
    const std::string found = pos < text.size() ? "'" + text.substr(pos, 1) + "'" : "input";
    reporter.Fail(*starts.first, "<yaml>", "YAML syntax error: unexpected " + found);
  }
  if (!starts.first || root.IsNull()) {
    reporter.Fail(starts.first.value_or(YAML::Mark::null_mark()), "<root>",
                  "the scene is empty; expected a map with at least name, start and goal");
  }
  if (starts.second) {
    reporter.Fail(*starts.second, "<root>",
                  "found a second YAML document; a scene file holds exactly one");
  }
  if (!root.IsMap()) {
    reporter.Fail(root.Mark(), "<root>",
                  "a scene must be a map of keys (name, duration, robot, start, goal, ...), "
                  "found " + Describe(root));
  }
  return root;
}

}  // namespace

Scene LoadSceneFromString(const std::string& yaml_text, const std::string& file_label) {
  const Reporter reporter(file_label);
  const YAML::Node root = ParseDocument(reporter, yaml_text);
  Scene scene;
  try {
    scene = ReadScene(reporter, root);
  } catch (const YAML::Exception& e) {
    // Not expected (the readers check node types first), but never let one escape.
    reporter.Fail(e.mark, "<yaml>", e.msg);
  }
  scene.source_path = file_label;
  scene.source_hash = Fnv1a64Hex(yaml_text);
  return scene;
}

Scene LoadScene(const std::string& path) {
  namespace fs = std::filesystem;
  const auto fail = [&path](const std::string& message) -> void {
    throw SceneError(path, 1, 1, "<file>", message);
  };
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    fail("no such file" + (fs::path(path).is_relative()
                               ? " (relative to the working directory " +
                                     fs::current_path(ec).string() + ")"
                               : std::string()));
  }
  if (fs::is_directory(status)) fail("is a directory, expected a YAML scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open the file for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) fail("reading the file failed");
  return LoadSceneFromString(bytes.str(), path);
}

}  // namespace testbed::engine
