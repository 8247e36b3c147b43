#pragma once

#include <cstddef>
#include <string>

namespace fp {

// Reads a whole file that should be small (a parameter list, a mission): a regular file only (not a device, a
// pipe or a folder, which may never end), and no more than maxBytes, so a wrong or hostile path cannot fill the
// memory. False and a sentence saying why otherwise.
bool readFileBounded(const std::string& path, size_t maxBytes, std::string& text, std::string* error);

} // namespace fp
