// libFuzzer target: a .waypoints (QGC WPL) file's text through the lenient reader; what it accepts is written by
// the strict formatter and must read back.
#include "FuzzSupport.h"

#include "interop/WaypointsFile.h"

#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const fp::WaypointsRead r = fp::readWaypointsText(text, "fuzz.waypoints");
    (void)r.diagnostics.toString();
    if (!r.ok) return 0;
    const std::string written = fp::formatWaypoints(r.items);
    const fp::WaypointsRead back = fp::readWaypointsText(written, "rewritten.waypoints");
    if (!back.ok || back.items.size() != r.items.size()) {
        std::fprintf(stderr, "accepted rows, written strictly, do not read back:\n%s\n%s\n", back.diagnostics.toString().c_str(), written.c_str());
        std::abort();
    }
    return 0;
}
