# The planning core: pure C++ (Eigen, GeographicLib, nlohmann-json, GDAL); nothing from Qt GUI or Qt3D.
add_library(fp_planner STATIC
  geo/LocalFrame.cpp
  terrain/AnalyticTerrain.cpp
  terrain/GridTerrain.cpp
  terrain/DemTerrain.cpp
  raster/GeoRaster.cpp
  raster/SampleMap.cpp
  raster/TileFetcher.cpp
  mission/Diagnostic.cpp
  mission/MissionJson.cpp
  mission/JsonFields.cpp
  mission/Validation.cpp
  mission/Workspace.cpp
  mission/ObstacleImport.cpp
  geometry/SegmentCircle.cpp
  geometry/ObstacleIndex.cpp
  formation/Formation.cpp
  flight/CopterModel.cpp
  flight/FlightMetrics.cpp
  cost/RangeTerm.cpp
  cost/SafetyTerm.cpp
  cost/SeparationTerm.cpp
  cost/AltitudeTerm.cpp
  cost/InspectionTerm.cpp
  cost/PathCost.cpp
  optim/ThreadPool.cpp
  optim/Gepso.cpp
  optim/Pso.cpp
  optim/Tlbo.cpp
  optim/CmaEs.cpp
  optim/Jde.cpp
  optim/ParamsJson.cpp
  optim/RunTracker.cpp
  optim/OptimizerFactory.cpp
  plan/PathCodec.cpp
  plan/RouteSeeder.cpp
  plan/StartPoints.cpp
  plan/SafetyAudit.cpp
  plan/FlightSchedule.cpp
  plan/Planner.cpp
  plan/PlanReport.cpp
  study/SceneGenerator.cpp
  study/Statistics.cpp
  study/Study.cpp
  study/StudyReport.cpp
  export/AtomicFile.cpp
  export/WaypointsWriter.cpp
  interop/MissionItem.cpp
  interop/WaypointsFile.cpp
  interop/QgcPlan.cpp
  interop/Kml.cpp
  interop/MissionImport.cpp
  interop/FlightFromMission.cpp
)
target_include_directories(fp_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(fp_planner PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${GEOGRAPHICLIB_LIBRARY} GDAL::GDAL Threads::Threads)
target_compile_options(fp_planner PRIVATE -Wall -Wextra)
