// grainflow render (being written).
#include "apps/commands.h"

namespace grainflow::cli {

int command_render(const std::vector<std::string>& /*args*/) {
  report_error("render: not available in this build yet");
  return exit_failure;
}

}  // namespace grainflow::cli
