# QtTest suites under ctest. Each is bounded by iterations and seeds, never by wall-clock time.
set(FP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared material beside the repository (optional)")

function(fp_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fp_planner Qt6::Test Qt6::Gui GDAL::GDAL)
  target_compile_definitions(${name} PRIVATE
    FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FP_SHARED_DIR="${FP_SHARED_DIR}"
    FP_CLI="$<TARGET_FILE:formation-planner-cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

fp_add_test(tst_geo)
fp_add_test(tst_locale)
fp_add_test(tst_terrain)
fp_add_test(tst_raster)
fp_add_test(tst_raster_budget)
fp_add_test(tst_geometry)
fp_add_test(tst_cost_terms)
fp_add_test(tst_formation)
fp_add_test(tst_flight)
fp_add_test(tst_scurve)
fp_add_test(tst_gepso)
fp_add_test(tst_optimizers)
fp_add_test(tst_study)
fp_add_test(tst_mission_file)
fp_add_test(tst_obstacle_import)
fp_add_test(tst_export)
fp_add_test(tst_interop)
fp_add_test(tst_planner)
fp_add_test(tst_route)
fp_add_test(tst_cost_fast)
fp_add_test(tst_stop_early)
fp_add_test(tst_verdict)
fp_add_test(tst_cli)
fp_add_test(tst_reliability)
add_dependencies(tst_reliability formation-planner-cli)
add_dependencies(tst_cli formation-planner-cli)

# Every export (three frames, with and without a cruise speed) against each reader's rules (Python, tools/check_mission_files.py).
add_test(NAME mission_file_readers COMMAND bash ${CMAKE_SOURCE_DIR}/tests/check_exports.sh $<TARGET_FILE:formation-planner-cli>)

# kill -9 during a plan's writes into a folder holding an earlier plan: never a mixed folder (docs/reliability.md
# has the 200-trial figure; CI runs 40).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME kill_plan_folder COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/kill_plan_folder.py
           $<TARGET_FILE:formation-planner-cli> ${CMAKE_SOURCE_DIR}/tests/fixtures/small.mission.json 40)
endif()

if(NOT FP_BUILD_GUI)
  return()
endif()

# The desktop app's setup, clicked through offscreen; and the same rendered on a real X server (Xvfb).
add_executable(tst_gui_setup tst_gui_setup.cpp)
target_link_libraries(tst_gui_setup PRIVATE fp_ui Qt6::Test GDAL::GDAL)
target_compile_definitions(tst_gui_setup PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}")
add_test(NAME tst_gui_setup COMMAND tst_gui_setup)
set_tests_properties(tst_gui_setup PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME tst_gui_setup_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:tst_gui_setup> windowShowsTheTileAndTheItems)
  set_tests_properties(tst_gui_setup_xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

# Issue 13's defects, each on the real widgets.
add_executable(tst_gui_defects tst_gui_defects.cpp)
target_link_libraries(tst_gui_defects PRIVATE fp_ui Qt6::Test GDAL::GDAL)
target_compile_definitions(tst_gui_defects PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}")
add_test(NAME tst_gui_defects COMMAND tst_gui_defects)
set_tests_properties(tst_gui_defects PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
if(XVFB_RUN)
  add_test(NAME tst_gui_defects_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:tst_gui_defects>
    theScaleBarStaysPutWhilePanning theToolbarDoesNotJump)
  set_tests_properties(tst_gui_defects_xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

# What an operator expects of the app (issue 13).
add_executable(tst_gui_operator tst_gui_operator.cpp)
target_link_libraries(tst_gui_operator PRIVATE fp_ui Qt6::Test GDAL::GDAL)
target_compile_definitions(tst_gui_operator PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}")
add_test(NAME tst_gui_operator COMMAND tst_gui_operator)
set_tests_properties(tst_gui_operator PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Mission > Fetch imagery on the real dialog, with file:// tiles the test writes.
add_executable(tst_gui_fetch_imagery tst_gui_fetch_imagery.cpp)
target_link_libraries(tst_gui_fetch_imagery PRIVATE fp_ui Qt6::Test)
target_compile_definitions(tst_gui_fetch_imagery PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}")
add_test(NAME tst_gui_fetch_imagery COMMAND tst_gui_fetch_imagery)
set_tests_properties(tst_gui_fetch_imagery PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The whole job on the shared real tile, under Xvfb (skips without it).
add_executable(tst_gui_clickthrough tst_gui_clickthrough.cpp)
target_link_libraries(tst_gui_clickthrough PRIVATE fp_ui Qt6::Test)
target_compile_definitions(tst_gui_clickthrough PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}")
if(XVFB_RUN)
  add_test(NAME tst_gui_clickthrough_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:tst_gui_clickthrough>)
  set_tests_properties(tst_gui_clickthrough_xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

add_executable(tst_gui_plan tst_gui_plan.cpp)
target_link_libraries(tst_gui_plan PRIVATE fp_ui Qt6::Test)
target_compile_definitions(tst_gui_plan PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}"
  FP_CLI="$<TARGET_FILE:formation-planner-cli>")
add_dependencies(tst_gui_plan formation-planner-cli)
add_test(NAME tst_gui_plan COMMAND tst_gui_plan)
set_tests_properties(tst_gui_plan PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The app's files byte for byte the command line's, and its coordinates typed and shown, under the comma-decimal
# locales operators use (Qt sets the user's locale in the app; issue 30): the tests fail if the locale is missing.
foreach(loc de_DE.UTF-8 vi_VN.UTF-8)
  string(REGEX REPLACE "\\..*" "" short ${loc})
  add_test(NAME tst_gui_plan_${short} COMMAND tst_gui_plan appPlansShowsAndExportsWhatTheCommandLineWrites)
  set_tests_properties(tst_gui_plan_${short} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=${loc}")
  add_test(NAME tst_gui_operator_${short} COMMAND tst_gui_operator placesAreTypedAndPasted)
  set_tests_properties(tst_gui_operator_${short} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=${loc}")
endforeach()
if(XVFB_RUN)
  add_test(NAME tst_gui_plan_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:tst_gui_plan> threeDViewRendersTerrainAndPaths)
  set_tests_properties(tst_gui_plan_xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()
