#include "apps/analyze_input.h"

#include <filesystem>

namespace grainflow::cli {

RunFileReader open_run_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw RunFileError("run file '" + path + "' does not exist");
  if (std::filesystem::is_directory(path, ec)) throw RunFileError("run file '" + path + "' is a directory");
  try {
    return RunFileReader(path);
  } catch (const RunFileError& e) {
    const std::string what = e.what();
    // H5Fopen fails on a file whose HDF5 signature is intact when the file is shorter than its
    // recorded end of file (truncated copy), or when a writer still holds its lock.
    if (what.find("cannot open") != std::string::npos)
      throw RunFileError("run file '" + path + "' has an HDF5 signature but HDF5 cannot open it: it is truncated or " +
                         "damaged, or locked by a process still writing it");
    throw;
  }
}

}  // namespace grainflow::cli
