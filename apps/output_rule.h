#pragma once
// The overwrite rule every command follows: no command writes over one of its inputs, and none
// writes over an existing file unless --overwrite is given. Checked before any work is done.
#include <string>
#include <vector>

namespace grainflow::cli {

/// Throws OutputError (exit 2) when `output` is one of `inputs` (the same file, by any path) or,
/// without `overwrite`, when it exists already. `what` names the option in the message ("-o").
void check_output_file(const std::string& output, const std::vector<std::string>& inputs, bool overwrite,
                       const std::string& what = "-o");

/// Creates the parent folders of `output` (as `analyze` does for its directory); throws OutputError
/// naming the folder when that fails or it is not writable.
void prepare_parent_directory(const std::string& output);

}  // namespace grainflow::cli
