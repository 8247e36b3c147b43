// formation-planner-cli generate: synthetic missions for studies and benchmarks, fixed by their seed.
#include "Commands.h"

#include "mission/MissionJson.h"
#include "study/SceneGenerator.h"

#include <iostream>

namespace fp::cli {

int runGenerate(const Args& a) {
    if (a.positional.size() != 1 || !a.has("out")) return usage("generate takes a scene kind, --seed N and --out MISSION");
    std::string err;
    std::uint64_t seed = 1;
    if (a.has("seed")) {
        auto v = parseInteger("seed", *a.get("seed"), 0, static_cast<long long>(kMaxSeed), &err);
        if (!v) return usage(err);
        seed = std::uint64_t(*v);
    }
    Mission m;
    if (!generateMission(a.positional[0], seed, m, &err)) return usage(err);
    if (!saveMissionFile(m, *a.get("out"), &err)) {
        std::cerr << err << "\n";
        return kExitIo;
    }
    std::cerr << "wrote " << *a.get("out") << " (" << m.obstacles.size() << " obstacles)\n";
    return kExitOk;
}

} // namespace fp::cli
