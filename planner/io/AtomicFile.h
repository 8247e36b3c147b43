#pragma once

#include <string>

namespace fp {

// Writes to a temporary file beside the target, flushes it to disk, then renames it over the target, so a
// crash or a full disk leaves either the old file or the new one, never half of either.
bool writeFileAtomically(const std::string& path, const std::string& contents, std::string* error);

} // namespace fp
