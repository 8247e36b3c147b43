# The desktop app's widgets and the document they edit. Qt Widgets; the planning core stays Qt-free.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg 3DCore 3DRender 3DExtras 3DInput OpenGL)
add_library(fp_ui STATIC
  MissionDocument.cpp
  MapView.cpp
  MapViewPlan.cpp
  MapViewImagery.cpp
  MapViewOverlay.cpp
  MapViewNavigation.cpp
  PlacesPanel.cpp
  ObstacleTableModel.cpp
  TextCellDelegate.cpp
  FormationPanel.cpp
  ProblemsPanel.cpp
  ProblemText.cpp
  SettingsPanel.cpp
  MainWindow.cpp
  MainWindowMenus.cpp
  MainWindowFiles.cpp
  PlanController.cpp
  ConvergenceChart.cpp
  ProfileView.cpp
  ExportDialog.cpp
  FlightPreview.cpp
  SceneBuilder.cpp
  ThreeDView.cpp
  ComparisonDialog.cpp
  AlgorithmText.cpp
  FetchImageryDialog.cpp
  VehicleParamsDialog.cpp
  TileFetchWorker.cpp
  AutomationProbe.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc
)
target_include_directories(fp_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fp_ui PRIVATE FP_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_link_libraries(fp_ui PUBLIC fp_planner Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::OpenGL)
target_compile_options(fp_ui PRIVATE -Wall -Wextra)
