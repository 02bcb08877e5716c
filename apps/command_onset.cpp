// grainflow onset (being written).
#include "apps/commands.h"

namespace grainflow::cli {

int command_onset(const std::vector<std::string>& /*args*/) {
  report_error("onset: not available in this build yet");
  return exit_failure;
}

}  // namespace grainflow::cli
