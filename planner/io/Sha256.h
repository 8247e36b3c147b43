#pragma once

#include <string>

namespace fp {

// The SHA-256 of a byte string, as 64 lower-case hex digits (FIPS 180-4). The plan folder's MANIFEST.txt lists
// each file's, so a reader can tell a whole plan from a mix (docs/reliability.md).
std::string sha256Hex(const std::string& bytes);

} // namespace fp
