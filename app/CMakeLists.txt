find_package(Qt6 REQUIRED COMPONENTS Gui Svg)

add_executable(formation-planner-cli
  cli/main.cpp cli/Args.cpp cli/PlanCommand.cpp cli/CompareCommand.cpp cli/GenerateCommand.cpp cli/InspectCommand.cpp cli/SimulateCommand.cpp cli/MapsCommand.cpp cli/FetchTilesCommand.cpp cli/ImportObstaclesCommand.cpp cli/SvgToPng.cpp)
target_link_libraries(formation-planner-cli PRIVATE fp_planner Qt6::Gui Qt6::Svg)
target_compile_options(formation-planner-cli PRIVATE -Wall -Wextra)

if(FP_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Widgets)
  add_executable(formation-planner gui/main.cpp)
  target_link_libraries(formation-planner PRIVATE fp_ui Qt6::Widgets)
  target_compile_options(formation-planner PRIVATE -Wall -Wextra)
endif()
