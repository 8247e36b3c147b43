#pragma once

#include "mission/Mission.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fp {

// Synthetic missions for studies and benchmarks, each fully determined by its seed, so figures in docs/ can
// be reproduced exactly:
// - "farm": rows of trees over a 1.2 km x 0.8 km box (default 600 trees), a slope and a broad hill;
// - "dense-orchard": the paper's box with hedgerow-like rows (up to 14 trees 5.2 m apart in each of 5 rows 9.5 m
//   apart, a 9 m headland at alternate ends): the formation has to snake between the rows;
// - "hill-orchard": the paper's box with a sparser orchard over a 6 m hill.
std::vector<std::string> generatedSceneKinds();
bool generateMission(const std::string& kind, std::uint64_t seed, Mission& out, std::string* error);

Mission makeFarmMission(int trees = 600, std::uint64_t seed = 2024);

// A commercial orchard block of `trees` trees (the benchmarks' 2,000 / 5,000 / 20,000): square sub-blocks of
// 100 m, each planted in east-west rows with its own row and tree spacing drawn from 4-6 m (the spacing of a real
// orchard; the formation does not fit between the rows), 14 m tracks between sub-blocks and round the block
// (where the formation does fit), take-off and landing in the block's south-west and north-east corners. Crowns
// 0.8-1.5 m in radius, 4.5-8 m tall (none can be overflown in the 4-5 m band); a gentle slope.
Mission makeOrchardBlockMission(int trees, std::uint64_t seed = 1);

} // namespace fp
