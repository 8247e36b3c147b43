// libFuzzer target: a QGroundControl .plan file's text through the reader (which must never throw).
#include "FuzzSupport.h"

#include "interop/QgcPlan.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const fp::PlanRead r = fp::readQgcPlanText(text, "fuzz.plan");
    (void)r.diagnostics.toString();
    return 0;
}
