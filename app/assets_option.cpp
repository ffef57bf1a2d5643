#include "app/assets_option.h"

#include <CLI/CLI.hpp>

#include "app/install_layout.h"

namespace testbed::app {

void AddAssetsOption(CLI::App* command, std::string* assets) {
  *assets = DefaultAssetDir().string();
  command
      ->add_option("--assets", *assets,
                   "Mesh directory (default: $TESTBED_ASSETS, else the installation's "
                   "share/testbed/assets, else assets/ beside the executable)")
      ->check(CLI::ExistingDirectory);
}

}  // namespace testbed::app
