#pragma once
// Opening the run file a subcommand reads, with the clearest message we can give for each way it
// can fail (missing, not HDF5, damaged or truncated, not a grainflow run file).
#include <string>

#include "engine/run_file_reader.h"

namespace grainflow::cli {

/// Opens `path`; throws RunFileError naming the file and the problem.
RunFileReader open_run_file(const std::string& path);

}  // namespace grainflow::cli
