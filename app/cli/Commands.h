#pragma once

#include "Args.h"
#include "ExitCodes.h"

#include "mission/Mission.h"

#include <optional>
#include <string>
#include <vector>

namespace fp::cli {

int usage(const std::string& why);
// Loads and validates, printing warnings and errors to stderr.
std::optional<Mission> load(const std::string& path);
bool writeOrSay(const std::string& path, const std::string& contents);

int runPlan(const Args& a);
int runCompare(const Args& a);
int runGenerate(const Args& a);
int runInspect(const Args& a);
int runSimulate(const Args& a);
int runMakeSampleMap(const Args& a);
int runFetchTiles(const Args& a);
int runImportObstacles(const Args& a);

// A chart to render: an SVG file's text and the PNG to write it to.
struct SvgChart {
    std::string svg;
    std::string pngPath;
};
// Renders each chart to a PNG of the given width (one thread a chart), each written atomically;
// false with the reasons of every chart that failed (the others are written).
bool svgToPngs(const std::vector<SvgChart>& charts, int widthPx, std::string* error);

} // namespace fp::cli
