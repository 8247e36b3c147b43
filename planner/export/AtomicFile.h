#pragma once
// Moved to io/AtomicFile.h (atomic writing is shared by missions, maps and exports, so it lives below them all);
// this forward keeps branches that still include the old path building.
#include "io/AtomicFile.h"
