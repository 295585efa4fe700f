// Whole-or-untouched file writes for the layer's outputs (GSM files, CSV maps): the text goes
// to a temporary file beside the target, which is then renamed over it.
#pragma once

#include <string>

namespace arplan::learning {

// Throws std::runtime_error naming `path` when the file cannot be written; the target is then
// unchanged and no temporary file is left behind.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace arplan::learning
