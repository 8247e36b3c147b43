#pragma once

#include "base/Diagnostic.h"
#include "mission/Mission.h"

#include <string>

namespace fp {

// Semantic checks of a parsed mission: every problem names the file, the field and a fix. Field names are
// those of the file's own format (mission or scene). Never throws.
void validateMission(const Mission& mission, const std::string& file, Diagnostics& diags);

} // namespace fp
