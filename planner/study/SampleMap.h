#pragma once

#include "mission/Mission.h"

#include <cstdint>
#include <string>

namespace fp {

// A realistic orthophoto and DEM of a mission, made from its own data, so a sample mission opens over a map whose
// trees stand where its obstacles are: soil and grass with texture, trees as crowns of leaves lit from the
// south-west with their shadows cast north-east, poles and sheds from above; the DEM samples the mission's
// terrain. Both are GeoTIFFs in the UTM zone of the workspace (as drone surveys deliver them), the image
// JPEG-compressed with overviews, the DEM as Float32 heights.
//
// Bounded: a side's resolution is coarsened until the image holds at most maxImagePixels and the DEM at most
// maxDemSamples (a 10 km box at 0.1 m would be 100,000^2 pixels); each pixel looks only at the obstacles whose
// crown or shadow can reach it. Both files are written to temporaries beside the targets and renamed over them
// once both are whole and flushed, so a full disk or a crash leaves the earlier files as they were.
struct SampleMapOptions {
    double imageResolutionM = 0.1;
    double demResolutionM = 0.5;
    double marginM = 8.0;
    std::uint64_t seed = 7;
    double maxImagePixels = 16e6;  // 48 MB of RGB, 4,000 x 4,000
    double maxDemSamples = 16e6;   // what a mission's DEM may hold over its box (docs/mission-format.md)
};

// What was written: the sizes, and the resolutions after any coarsening.
struct SampleMapWritten {
    int imageWidth = 0, imageHeight = 0, demWidth = 0, demHeight = 0;
    double imageResolutionM = 0.0, demResolutionM = 0.0;
};

// Why the pair cannot be written as one change (empty: it can): the image and the DEM must be two files of one folder.
std::string sampleMapPairProblem(const std::string& imagePath, const std::string& demPath);

bool writeSampleMap(const Mission& mission, const std::string& imagePath, const std::string& demPath, const SampleMapOptions& options,
                    std::string* error, SampleMapWritten* written = nullptr);

} // namespace fp
