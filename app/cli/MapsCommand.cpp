// formation-planner-cli make-sample-map: the orthophoto and DEM of a mission, from its own data.
#include "Commands.h"

#include "io/TextFormat.h"
#include "study/SampleMap.h"

#include <iostream>

namespace fp::cli {

int runMakeSampleMap(const Args& a) {
    if (a.positional.size() != 1 || !a.has("image") || !a.has("dem"))
        return usage("make-sample-map takes a mission, --image OUT.tif and --dem OUT.tif");
    const std::string pairProblem = sampleMapPairProblem(*a.get("image"), *a.get("dem"));
    if (!pairProblem.empty()) return usage(pairProblem);
    auto mission = load(a.positional[0]);
    if (!mission) return kExitBadInput;
    // The map is drawn from the mission's own terrain description: a DEM-backed mission would copy itself.
    SampleMapOptions opt;
    std::string err;
    SampleMapWritten w;
    if (!writeSampleMap(*mission, *a.get("image"), *a.get("dem"), opt, &err, &w)) {
        std::cerr << err << "\n";
        return kExitIo;
    }
    // Say when the box made a side coarser than the defaults (the image is bounded to 16 million pixels).
    std::cerr << "wrote " << *a.get("image") << " (" << w.imageWidth << " x " << w.imageHeight << " px at "
              << formatText("%.2f", w.imageResolutionM) << " m" << (w.imageResolutionM > opt.imageResolutionM ? ", coarser than 0.10 m to stay within 16 million pixels" : "")
              << ") and " << *a.get("dem") << " (" << w.demWidth << " x " << w.demHeight << " at " << formatText("%.2f", w.demResolutionM) << " m)\n";
    return kExitOk;
}

} // namespace fp::cli
