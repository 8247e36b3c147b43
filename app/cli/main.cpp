// formation-planner-cli: everything the GUI plans, headless and scriptable.
#include "Commands.h"

#include "io/AtomicFile.h"
#include "mission/MissionJson.h"
#include "optim/ThreadPool.h"

#include <iostream>

namespace fp::cli {

// The commands' synopses. Each command's options here are the ones its table entry below declares, and the
// README's synopsis gives the same (tst_cli's everyCommandTakesItsOwnOptions compares the three).
const char* kSynopses =
    "usage:\n"
    "  formation-planner-cli plan MISSION_OR_SCENE --out DIR [--algorithm A] [--seed N] [--particles N]\n"
    "                        [--iterations N] [--waypoints N] [--threads N] [--no-route-seed] [--speed M_S]\n"
    "                        [--altitude-frame relative|absolute|terrain] [--allow-out-of-band] [--quiet]\n"
    "                        [--start-utc HH:MM:SS] [--vehicle-params FILE.param]\n"
    "                        (the drones leave together at --start-utc, the UTC time of day: without it no file is written)\n"
    "  formation-planner-cli compare MISSION_OR_SCENE --out DIR [--runs 30] [--algorithms gepso,pso,theta-pso,tlbo]\n"
    "                        [--particles N] [--iterations N | --evaluations N] [--seed N] [--threads N] [--no-route-seed]\n"
    "                        [--quiet]\n"
    "  formation-planner-cli generate KIND --seed N --out MISSION   (KIND: farm, dense-orchard, hill-orchard)\n"
    "  formation-planner-cli inspect MISSION_FILE.waypoints|.txt|.plan [--mission M [--drone NAME]]   (read and audit a GCS mission)\n"
    "  formation-planner-cli simulate PLAN_DIR | FILE.waypoints|.plan... --mission M [--out DIR] [--wpnav-speed 10]\n"
    "                        [--speed-up 2.5] [--speed-dn 1.5] [--accel 2.5] [--accel-z 1] [--land-speed 0.5] [--radius 2]\n"
    "                        [--step 0.0025] [--max-formation-error 0.3] [--max-arrival-spread 0.25]\n"
    "                        [--vehicle-params FILE.param] [--start-skew S] [--lead S]\n"
    "                        (fly the drones' missions with a model of ArduCopter; 2 when a limit is broken)\n"
    "  formation-planner-cli make-sample-map MISSION --image OUT.tif --dem OUT.tif   (an orthophoto and DEM from the mission)\n"
    "  formation-planner-cli fetch-tiles --url TEMPLATE --box S,W,N,E --zoom Z --out OUT.tif [--cache DIR]\n"
    "  formation-planner-cli import-obstacles FILE.csv|.geojson --mission M --out NEW_M [--crs EPSG:N]   (points as obstacles)\n"
    "  formation-planner-cli validate MISSION_OR_SCENE\n"
    "  formation-planner-cli convert SCENE --out MISSION   (a benchmark scene as a mission file)\n"
    "  formation-planner-cli help | COMMAND --help\n";

// The synopses, then every exit status from the one list (ExitCodes.h).
std::string usageText() {
    std::string text = kSynopses;
    text += "exit status:\n";
    for (const ExitStatus& s : kExitStatuses) text += "  " + std::to_string(s.code) + (s.code < 10 ? "   " : "  ") + s.meaning + "\n";
    return text;
}

int usage(const std::string& why) {
    std::cerr << "formation-planner-cli: " << why << "\n" << usageText();
    return kExitUsage;
}

bool writeOrSay(const std::string& path, const std::string& contents) {
    std::string err;
    if (writeFileAtomically(path, contents, &err)) return true;
    std::cerr << err << "\n";
    return false;
}

std::optional<fp::Mission> load(const std::string& path) {
    fp::MissionLoad load = fp::loadMissionFile(path);
    for (const auto& d : load.diagnostics.items)
        if (!d.isError()) std::cerr << d.toString() << "\n";
    if (!load.ok) {
        for (const auto& d : load.diagnostics.items)
            if (d.isError()) std::cerr << d.toString() << "\n";
        return std::nullopt;
    }
    return load.mission;
}

int runValidate(const Args& a) {
    if (a.positional.size() != 1) return usage("validate takes one mission or scene file");
    auto mission = load(a.positional[0]);
    if (!mission) return kExitBadInput;
    std::cerr << a.positional[0] << ": valid (" << mission->obstacles.size() << " obstacles, " << mission->drones.size() << " drones)\n";
    return kExitOk;
}

int runConvert(const Args& a) {
    if (a.positional.size() != 1 || !a.has("out")) return usage("convert takes one scene file and --out MISSION");
    auto mission = load(a.positional[0]);
    if (!mission) return kExitBadInput;
    std::string err;
    if (!fp::saveMissionFile(*mission, *a.get("out"), &err)) {
        std::cerr << err << "\n";
        return kExitIo;
    }
    return kExitOk;
}

struct Command {
    const char* name;
    int (*run)(const Args&);
    CommandOptions options;
};

// Every command and the options it takes, as kSynopses gives them.
const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"plan", runPlan,
         {{"out", "algorithm", "seed", "particles", "iterations", "waypoints", "threads", "speed", "altitude-frame", "start-utc", "vehicle-params"},
          {"no-route-seed", "allow-out-of-band", "quiet"}}},
        {"compare", runCompare,
         {{"out", "runs", "algorithms", "particles", "iterations", "evaluations", "seed", "threads"}, {"no-route-seed", "quiet"}}},
        {"generate", runGenerate, {{"seed", "out"}, {}}},
        {"inspect", runInspect, {{"mission", "drone"}, {}}},
        {"simulate", runSimulate,
         {{"mission", "out", "wpnav-speed", "speed-up", "speed-dn", "accel", "accel-z", "land-speed", "radius", "step",
           "max-formation-error", "max-arrival-spread", "vehicle-params", "start-skew", "lead"},
          {}}},
        {"make-sample-map", runMakeSampleMap, {{"image", "dem"}, {}}},
        {"fetch-tiles", runFetchTiles, {{"url", "box", "zoom", "out", "cache"}, {}}},
        {"import-obstacles", runImportObstacles, {{"mission", "out", "crs"}, {}}},
        {"validate", runValidate, {{}, {}}},
        {"convert", runConvert, {{"out"}, {}}},
        {"help", nullptr, {{}, {}}},
    };
    return table;
}

const Command* findCommand(const std::string& name) {
    for (const Command& c : commands())
        if (name == c.name) return &c;
    return nullptr;
}

} // namespace fp::cli

int main(int argc, char** argv) {
    using namespace fp::cli;
    // "formation-planner-cli --help" alone is the usage, as "help" is.
    if (argc == 2 && std::string(argv[1]) == "--help") {
        std::cout << usageText();
        return kExitOk;
    }
    std::string err;
    auto args = parseArgs(argc, argv, [](const std::string& name) -> const CommandOptions* {
        const Command* c = findCommand(name);
        return c ? &c->options : nullptr;
    }, &err);
    if (!args) return usage(err);
    const Command* command = findCommand(args->command);
    if (!command->run || args->has("help")) {
        std::cout << usageText();
        return kExitOk;
    }
    try {
        return command->run(*args);
    } catch (const fp::ThreadStartError& e) {
        std::cerr << "formation-planner-cli: " << e.what() << ". Fix: ask for fewer threads (--threads, or 0 for one per core).\n";
        return kExitThreads;
    } catch (const std::exception& e) {
        // Nothing should throw this far; if it does, say so rather than abort with a core dump.
        std::cerr << "formation-planner-cli: internal error: " << e.what() << "\n";
        return kExitInternal;
    }
}
