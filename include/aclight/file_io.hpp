// Whole files: one reader and the one atomic writer every output of the library and the CLI goes
// through (docs/architecture.md "Files"). A writer never leaves a half-written file behind: the
// bytes go to a temporary file of a unique name beside the target (created with O_EXCL), are
// flushed to disk (fsync), and the file is renamed into place, so two processes or threads
// writing the same path each replace it whole and the last rename wins.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

// Writes bytes to `path` atomically (unique temporary file in the same directory, fsync, then
// rename). Errors name the path and the system's reason.
ACLIGHT_API Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);
// Reads a whole file.
ACLIGHT_API Result<std::vector<std::uint8_t>> read_file(const std::string& path);

}  // namespace aclight
