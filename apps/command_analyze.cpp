// grainflow analyze (being written).
#include "apps/commands.h"

namespace grainflow::cli {

int command_analyze(const std::vector<std::string>& /*args*/) {
  report_error("analyze: not available in this build yet");
  return exit_failure;
}

}  // namespace grainflow::cli
