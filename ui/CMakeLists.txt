# The desktop app's widgets and the document they edit. Qt Widgets; the planning core stays Qt-free.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg 3DCore 3DRender 3DExtras 3DInput OpenGL)
add_library(fp_ui STATIC
  document/MissionDocument.cpp
  document/Autosave.cpp
  document/RecentFiles.cpp
  document/RasterChoice.cpp
  map/MapView.cpp
  map/MapViewPlan.cpp
  map/MapViewImagery.cpp
  map/MapViewOverlay.cpp
  map/MapViewNavigation.cpp
  panels/PlacesPanel.cpp
  panels/ObstacleTableModel.cpp
  panels/TextCellDelegate.cpp
  panels/FormationPanel.cpp
  panels/ProblemsPanel.cpp
  text/ProblemText.cpp
  panels/SettingsPanel.cpp
  window/MainWindow.cpp
  window/MainWindowMenus.cpp
  window/MainWindowFiles.cpp
  planning/PlanController.cpp
  planning/StudyController.cpp
  planning/PlanSession.cpp
  planning/PlanExport.cpp
  planning/ExportScheduler.cpp
  text/PlanText.cpp
  charts/ConvergenceChart.cpp
  charts/ProfileView.cpp
  dialogs/ExportDialog.cpp
  panels/FlightPreview.cpp
  view3d/SceneBuilder.cpp
  view3d/ThreeDView.cpp
  dialogs/ComparisonDialog.cpp
  text/AlgorithmText.cpp
  dialogs/FetchImageryDialog.cpp
  dialogs/VehicleParamsDialog.cpp
  imagery/TileFetchWorker.cpp
  imagery/ImageryLoader.cpp
  window/AutomationProbe.cpp
  results/DroneResultsPanel.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc
)
target_include_directories(fp_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fp_ui PRIVATE FP_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_link_libraries(fp_ui PUBLIC fp_planner Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::OpenGL)
target_compile_options(fp_ui PRIVATE -Wall -Wextra)
