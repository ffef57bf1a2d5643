#include "app/scene_options.h"

#include <CLI/CLI.hpp>

#include "config/config_issue.h"
#include "scene/scene.h"

namespace testbed::app {

std::string MissingEqualsMessage(const std::string& text) {
  if (text.find('=') != std::string::npos) return "";
  // The example puts '=' where the first blank was: `--set 'a b'` meant --set a=b.
  constexpr const char* kBlanks = " \t";
  const size_t key_end = text.find_first_of(kBlanks);
  const std::string key = text.substr(0, key_end);
  const size_t value_start = key_end == std::string::npos ? key_end : text.find_first_not_of(kBlanks, key_end);
  const std::string value = value_start == std::string::npos ? "VALUE" : text.substr(value_start);
  std::string example = key.empty() ? "controller.cost=ppf" : key + "=" + value;
  if (example.find_first_of(kBlanks) != std::string::npos) example = "'" + example + "'";
  return "--set " + config::Quoted(text) + ": expected KEY=VALUE (e.g. --set " + example + ")";
}

void AddOverrideOptions(CLI::App* command, Overrides* overrides) {
  command
      ->add_option_function<std::vector<std::string>>(
          "--set", [](const std::vector<std::string>&) {},
          "Override a scene key: KEY=VALUE, VALUE in YAML (a map or sequence replaces the whole "
          "subtree), e.g. --set controller.cost=ppf, --set 'controller={type: lqr}', "
          "--set obstacles[0].motion.velocity=[0,-0.2]; repeatable, applied in order")
      ->each([overrides](const std::string& v) {
        // Thrown while parsing: a value split off by a blank would be an unexpected argument.
        if (const std::string problem = MissingEqualsMessage(v); !problem.empty()) throw config::InputError(problem);
        overrides->push_back(config::Set(v));
      })
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command
      ->add_option_function<std::vector<std::string>>(
          "--unset", [](const std::vector<std::string>&) {},
          "Remove a scene key (its default applies), e.g. --unset controller.apf; repeatable")
      ->each([overrides](const std::string& v) { overrides->push_back(config::Unset(v)); })
      ->type_name("KEY")
      ->allow_extra_args(false);
}

void AddPlantOption(CLI::App* command, Overrides* overrides) {
  command
      ->add_option_function<std::string>(
          "--plant", [](const std::string&) {}, "Override the scene's plant (same as --set plant=...)")
      ->each([overrides](const std::string& v) { overrides->push_back(config::Set("plant=" + v, "--plant " + v)); })
      ->check(CLI::IsMember(scene::kPlantTypeNames.Names()));
}

void AddOutputFlags(CLI::App* command, Overrides* overrides, const std::string& render_help) {
  command->add_flag_callback(
      "--no-plots", [overrides] { overrides->push_back(config::Set("output.plots=false", "--no-plots")); },
      "Do not draw plots/ (gnuplot); same as --set output.plots=false");
  command->add_flag_callback(
      "--render", [overrides] { overrides->push_back(config::Set("output.render.enabled=true", "--render")); },
      render_help);
}

}  // namespace testbed::app
