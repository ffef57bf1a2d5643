#include "python/python_scene.h"

#include <cstdlib>

#include "config/key_path.h"
#include "config/scene_error.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"

namespace testbed::python {
namespace py = pybind11;
namespace {

std::shared_ptr<const scene::ValidScene> Load(const std::string& source, bool is_text,
                                              const std::vector<config::Override>& overrides) {
  py::gil_scoped_release unlocked;  // reading a file, perhaps loading a plug-in
  return std::make_shared<const scene::ValidScene>(is_text ? scene::LoadSceneFromString(source, "<string>", overrides)
                                                           : scene::LoadScene(source, overrides));
}

py::object ScalarValue(const config::Node& n) {
  if (n.quoted) return py::str(n.text);
  const std::string& t = n.text;
  if (t == "true" || t == "True") return py::bool_(true);
  if (t == "false" || t == "False") return py::bool_(false);
  if (t == "null" || t == "~" || t.empty()) return py::none();
  char* end = nullptr;
  const long long i = std::strtoll(t.c_str(), &end, 10);
  if (end && *end == '\0') return py::int_(i);
  const double x = std::strtod(t.c_str(), &end);
  if (end && *end == '\0') return py::float_(x);
  if (t == ".nan") return py::float_(std::nan(""));
  if (t == ".inf") return py::float_(HUGE_VAL);
  if (t == "-.inf") return py::float_(-HUGE_VAL);
  return py::str(t);
}

py::object NodeValue(const config::Node& n) {
  switch (n.kind) {
    case config::Node::Kind::kNull: return py::none();
    case config::Node::Kind::kScalar: return ScalarValue(n);
    case config::Node::Kind::kSequence: {
      py::list l;
      for (const config::Node& item : n.items) l.append(NodeValue(item));
      return l;
    }
    case config::Node::Kind::kMap: {
      py::dict d;
      for (const config::Node::Entry& e : n.entries) d[py::str(e.key)] = NodeValue(e.value);
      return d;
    }
  }
  return py::none();
}

config::Node::Entry Entry(std::string key, config::Node value, const config::Source& at) {
  return config::Node::Entry{std::move(key), at, std::move(value)};
}

}  // namespace

PythonScene::PythonScene(std::string source, bool is_text, std::vector<config::Override> overrides)
    : source_(std::move(source)),
      is_text_(is_text),
      overrides_(std::move(overrides)),
      valid_(Load(source_, is_text_, overrides_)) {}

PythonScene PythonScene::WithChanges(const std::vector<config::Override>& overrides) const {
  std::vector<config::Override> all = overrides_;
  all.insert(all.end(), overrides.begin(), overrides.end());
  return PythonScene(source_, is_text_, std::move(all));
}

py::object PythonScene::Get(const std::string& key) const {
  std::string error;
  const config::KeyPath path = config::ParseKeyPath(key, 1, &error);
  if (!error.empty()) throw config::InputError("scene key '" + key + "': " + error);
  const config::Node root = scene::ParseSceneDocument(ExportText(), valid_->get().source_path);
  const std::optional<config::Node> node = config::FindNode(root, path);
  if (!node) {
    const std::string why = config::UndeclaredKeyMessage(path, scene::SceneOverrideSchema());
    throw config::InputError(why.empty() ? "scene key '" + key + "' is not set in " + valid_->get().name : why);
  }
  return NodeValue(*node);
}

std::string PythonScene::ExportText() const { return scene::CanonicalSceneYaml(*valid_); }

std::string PythonScene::Hash() const { return scene::SceneHash(*valid_); }

config::Node PythonController(const config::Node* controller, const std::string& name, const config::Source& at) {
  config::Node c = config::Node::Map(at);
  c.entries.push_back(Entry("type", config::Node::Scalar("python", false, at), at));
  c.entries.push_back(Entry("name", config::Node::Scalar(name, true, at), at));
  if (controller) {
    if (const config::Node* filter = controller->Find("safety_filter"))
      c.entries.push_back(Entry("safety_filter", *filter, at));
  }
  return c;
}

scene::ValidScene WithPythonLaw(const scene::ValidScene& valid, const std::string& name) {
  const scene::Scene& s = valid;
  config::Node root = scene::ParseSceneDocument(scene::CanonicalSceneYaml(s), s.source_path);
  config::Node::Entry* controller = root.FindEntry("controller");
  config::Source at;
  at.label = std::make_shared<const std::string>(s.source_path.empty() ? "<scene>" : s.source_path);
  config::Node law = PythonController(controller ? &controller->value : nullptr, name, at);
  if (controller) {
    controller->value = std::move(law);
  } else {
    root.entries.push_back(Entry("controller", std::move(law), at));
  }
  scene::ValidScene out = scene::SceneFromDocument(root, s.source_path);
  return out;
}

std::string YamlValueText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  return py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>();
}

}  // namespace testbed::python
