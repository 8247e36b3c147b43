# libFuzzer targets over every reader (FP_FUZZ=ON, clang; tools/fuzz.sh builds and runs them). The planner library
# is built with -fsanitize=fuzzer-no-link,address,undefined by the top-level CMakeLists when FP_FUZZ is on.
function(fp_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fp_planner GDAL::GDAL)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fp_add_fuzzer(fuzz_mission fuzz_mission.cpp)
fp_add_fuzzer(fuzz_waypoints fuzz_waypoints.cpp)
fp_add_fuzzer(fuzz_qgc_plan fuzz_qgc_plan.cpp)
fp_add_fuzzer(fuzz_obstacles_csv fuzz_obstacles.cpp)
fp_add_fuzzer(fuzz_obstacles_geojson fuzz_obstacles.cpp)
target_compile_definitions(fuzz_obstacles_geojson PRIVATE FP_FUZZ_GEOJSON)
fp_add_fuzzer(fuzz_raster fuzz_raster.cpp)
fp_add_fuzzer(fuzz_tile fuzz_tile.cpp)
