#include "apps/output_rule.h"

#include <filesystem>
#include <system_error>

#include "apps/analyze_output.h"

namespace grainflow::cli {

namespace fs = std::filesystem;

void check_output_file(const std::string& output, const std::vector<std::string>& inputs, bool overwrite,
                       const std::string& what) {
  std::error_code ec;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const bool same = fs::exists(input, ec) && fs::exists(output, ec) ? fs::equivalent(input, output, ec)
                                                                      : fs::weakly_canonical(input, ec) ==
                                                                            fs::weakly_canonical(output, ec);
    if (same)
      throw OutputError(what + " '" + output + "' is the input '" + input +
                        "': no command writes over its input; choose another output path");
  }
  if (fs::exists(output, ec) && !overwrite)
    throw OutputError(what + " '" + output + "' exists: pass --overwrite to replace it, or choose another path");
  if (fs::is_directory(output, ec)) throw OutputError(what + " '" + output + "' is a directory, not a file path");
}

void prepare_parent_directory(const std::string& output) {
  const fs::path parent = fs::absolute(output).parent_path();
  prepare_output_directory(parent.string());
}

}  // namespace grainflow::cli
