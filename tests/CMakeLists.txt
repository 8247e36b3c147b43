# QtTest suites under ctest. Each is bounded by iterations and seeds, never by wall-clock time.
set(FP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared material beside the repository (optional)")

# Every QtTest suite runs through tests/qtest.sh: QtTest exits 0 when it skips, and the script turns a pass with
# skips into 77, ctest's SKIP_RETURN_CODE here, so ctest reports the suite as skipped rather than passed (a
# failure stays a failure). fp_add_qtest(NAME n COMMAND cmd... [EXCEPT functions...] [ENVIRONMENT vars...])
function(fp_add_qtest)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME" "COMMAND;EXCEPT;ENVIRONMENT")
  set(except)
  if(arg_EXCEPT)
    list(JOIN arg_EXCEPT "," joined)
    set(except --except ${joined})
  endif()
  add_test(NAME ${arg_NAME} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/qtest.sh ${except} ${arg_COMMAND})
  set_tests_properties(${arg_NAME} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${arg_ENVIRONMENT}")
endfunction()

# FP_PCH (set by .ci/run for its cold builds): the third-party headers the suites include (QtTest, Eigen,
# nlohmann-json, and the GUI suites' Qt Widgets) parsed once for all suites, not once each: 3-6 s of each
# suite's compile. Every suite of a kind shares the first one's precompiled header (REUSE_FROM), so they must have
# the same compile definitions, hence FP_CLI on every GUI suite. Off by default: ccache, which serves day-to-day
# builds better, does not cache a compile that uses a precompiled header without extra settings.
option(FP_PCH "Precompile the test suites' third-party headers once (CI's cold builds)" OFF)
function(fp_use_test_pch target kind)
  if(NOT FP_PCH)
    return()
  endif()
  get_property(provider GLOBAL PROPERTY FP_PCH_PROVIDER_${kind})
  if(provider)
    target_precompile_headers(${target} REUSE_FROM ${provider})
    return()
  endif()
  set(headers "<QtTest>" "<Eigen/Dense>" "<nlohmann/json.hpp>" "<cmath>" "<functional>" "<map>" "<memory>" "<string>" "<vector>")
  if(kind STREQUAL "gui")
    list(APPEND headers "<QtWidgets>")
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
  set_property(GLOBAL PROPERTY FP_PCH_PROVIDER_${kind} ${target})
endfunction()

# fp_add_test(NAME [PROCESS_LOOPS f...]): PROCESS_LOOPS are functions that start many whole CLI processes in a
# loop (every fixture, every frame, every option). They run in a ctest test of their own, NAME_process_loops,
# labelled release_only: under the sanitizers each process pays ASan's start-up, and what they test there is the
# files and exit statuses, whose parsers are fuzzed and tested in-process under the sanitizers anyway.
function(fp_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PROCESS_LOOPS")
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fp_planner Qt6::Test Qt6::Gui GDAL::GDAL)
  target_compile_definitions(${name} PRIVATE
    FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FP_SHARED_DIR="${FP_SHARED_DIR}"
    FP_CLI="$<TARGET_FILE:formation-planner-cli>")
  fp_use_test_pch(${name} core)
  fp_add_qtest(NAME ${name} COMMAND $<TARGET_FILE:${name}> EXCEPT ${arg_PROCESS_LOOPS} ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  if(arg_PROCESS_LOOPS)
    fp_add_qtest(NAME ${name}_process_loops COMMAND $<TARGET_FILE:${name}> ${arg_PROCESS_LOOPS}
                 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    set_tests_properties(${name}_process_loops PROPERTIES LABELS release_only)
  endif()
endfunction()

fp_add_test(tst_geo)
fp_add_test(tst_locale)
fp_add_test(tst_terrain)
fp_add_test(tst_raster)
fp_add_test(tst_raster_budget)
fp_add_test(tst_tiles)
fp_add_test(tst_geometry)
fp_add_test(tst_cost_terms)
fp_add_test(tst_formation)
fp_add_test(tst_flight)
fp_add_test(tst_scurve)
fp_add_test(tst_params)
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
fp_add_test(tst_drone_results)
# The command line's loops over fixtures, frames and options, and its longest flights, in Release only (above).
fp_add_test(tst_cli PROCESS_LOOPS malformedInputExitsNonZeroWithTheReason inspectGivesOneVerdictForEveryFrameAndFormat
            whatThePlannerAcceptsItsReadersRead aCommandRefusesAnOptionItDoesNotTake everyCommandTakesItsOwnOptions
            simulateFliesTheFilesSwitchedOnOneByOne simulateAddsItsOutputsToThePlanFoldersManifest
            aNewPlanRemovesTheEarlierSimulation outOfBandExitsThreeAndWritesNoMissionWithoutTheOverride
            progressSaysWhatTheCostJudgedNotTheVerdict)
fp_add_test(tst_reliability)
add_dependencies(tst_reliability formation-planner-cli)
add_dependencies(tst_cli formation-planner-cli)

# Every export (three frames, with and without a cruise speed) against each reader's rules (Python, tools/check_mission_files.py);
# skipped (77) where ../shared's real ground-station files are absent.
add_test(NAME mission_file_readers COMMAND bash ${CMAKE_SOURCE_DIR}/tests/check_exports.sh $<TARGET_FILE:formation-planner-cli>)
set_tests_properties(mission_file_readers PROPERTIES SKIP_RETURN_CODE 77)

# kill -9 during a plan's writes into a folder holding an earlier plan: never a mixed folder (docs/reliability.md
# has the 200-trial figure; CI runs 40, half of them in the file-by-file fallback, then the fallback killed at each
# of its steps in turn, about 13; after each kill a reader rolls a left journal back and the folder is one whole plan).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME kill_plan_folder COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/kill_plan_folder.py
           $<TARGET_FILE:formation-planner-cli> ${CMAKE_SOURCE_DIR}/tests/fixtures/small.mission.json 40)
  # A full disk (a file-size limit) while a plan replaces an earlier one, swapped whole and in the file-by-file
  # fallback (a folder holding a subfolder): never a mixed folder (issue 31, point 6; 30 runs of about 0.2 s).
  add_test(NAME full_disk_plan_folder COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/full_disk_plan_folder.py
           $<TARGET_FILE:formation-planner-cli> ${CMAKE_SOURCE_DIR}/tests/fixtures/small.mission.json 20)
  # fetch-tiles against a hostile tile server on 127.0.0.1 (issue 31): VRT, 1 GiB, gzip bomb, drip, no answer, ...
  # Each run must end within 60 s (the script's bound, issue 31's figure); the control and 15 cases take about 55 s
  # in all, 30 of them the trickle that only the tile's 30 s bound stops, so ctest's bound is its 18 runs x 60 s.
  add_test(NAME hostile_tiles COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/hostile_tiles.py $<TARGET_FILE:formation-planner-cli>)
  # Most of its time is waiting on the server's slow answers, not CPU: it starts first (COST) and tools/test.sh gives
  # ctest one slot more than the cores, so the other suites run beside its waits instead of after them.
  set_tests_properties(hostile_tiles PROPERTIES TIMEOUT 1080 COST 10000)
  # A skipped suite is reported as skipped, and a missing ../shared fails where FP_REQUIRE_SHARED says it is there.
  add_test(NAME skips_are_reported COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/check_skips.py
           ${CMAKE_CURRENT_SOURCE_DIR}/qtest.sh $<TARGET_FILE:tst_interop> ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CTEST_COMMAND})
  set_tests_properties(skips_are_reported PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  # Loops of whole CLI processes (kills, full disks, every export through the readers' rules) test the files'
  # transactions, not memory: they run once, in Release; tools/sanitize.sh leaves out what is labelled release_only
  # and says so. Their inputs' parsers are fuzzed and tested in-process under the sanitizers.
  # docs/results.md's claims: its small-budget table (the sample, 10 runs of 30 particles x 30 iterations, seeds
  # 1-10, every algorithm) rerun, its rows compared with the page's and the page's claims on it checked
  # (tools/results.py --check). The page's full-budget claims are checked by tools/results.sh when it writes the page.
  # Release only: the page's figures are a Release build's, and the sanitizers' clang build need not give them digit
  # for digit.
  add_test(NAME results_claims COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/results.py --check
           --cli $<TARGET_FILE:formation-planner-cli> --threads 2)
  set_tests_properties(kill_plan_folder full_disk_plan_folder hostile_tiles results_claims PROPERTIES LABELS release_only)
  # The planner's folders include only those below them (docs/architecture.md's layers), and nothing of Qt.
  add_test(NAME planner_layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/check_layers.py ${CMAKE_SOURCE_DIR})
  # Each file-local helper's name is unique within its library, so the unity build (CI's) cannot clash whichever
  # files share a batch.
  add_test(NAME unity_names COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/check_unity_names.py ${CMAKE_SOURCE_DIR})
endif()
set_tests_properties(mission_file_readers PROPERTIES LABELS release_only)

if(NOT FP_BUILD_GUI)
  return()
endif()

# A suite of the desktop app: run offscreen, and on a real X server (Xvfb) for what needs pixels.
#   fp_add_gui_test(NAME [CLI] [ONLY_XVFB] [XVFB f...] [XVFB_ONLY f...] [LOCALES f...])
# CLI: it runs formation-planner-cli (FP_CLI). XVFB: functions run offscreen and again under Xvfb (NAME_xvfb).
# XVFB_ONLY: functions that need a real X server, left out of the offscreen run and run under Xvfb. ONLY_XVFB: the
# whole suite runs under Xvfb only. LOCALES: functions run again under each comma-decimal locale operators use
# (NAME_de_DE, NAME_vi_VN; Qt sets the user's locale in the app, issue 30), failing if the locale is missing.
# Without xvfb-run, NAME_xvfb is reported as skipped, saying why.
find_program(XVFB_RUN xvfb-run)
function(fp_add_gui_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "CLI;ONLY_XVFB" "" "XVFB;XVFB_ONLY;LOCALES")
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fp_ui Qt6::Test GDAL::GDAL)
  # FP_CLI on every suite, so they all share one precompiled header (fp_use_test_pch); CLI suites depend on it.
  target_compile_definitions(${name} PRIVATE FP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FP_SHARED_DIR="${FP_SHARED_DIR}"
    FP_CLI="$<TARGET_FILE:formation-planner-cli>")
  fp_use_test_pch(${name} gui)
  if(arg_CLI)
    add_dependencies(${name} formation-planner-cli)
  endif()
  if(NOT arg_ONLY_XVFB)
    fp_add_qtest(NAME ${name} COMMAND $<TARGET_FILE:${name}> EXCEPT ${arg_XVFB_ONLY} ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  if(arg_ONLY_XVFB OR arg_XVFB OR arg_XVFB_ONLY)
    if(XVFB_RUN)
      fp_add_qtest(NAME ${name}_xvfb
        COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}> ${arg_XVFB} ${arg_XVFB_ONLY}
        ENVIRONMENT "QT_QPA_PLATFORM=xcb")
    else()
      add_test(NAME ${name}_xvfb COMMAND bash -c "echo 'SKIP: xvfb-run is not installed, so the tests of ${name} on a real X server did not run (tools/deps.sh installs it)'; exit 77")
      set_tests_properties(${name}_xvfb PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endif()
  foreach(loc de_DE.UTF-8 vi_VN.UTF-8)
    if(arg_LOCALES)
      string(REGEX REPLACE "\\..*" "" short ${loc})
      fp_add_qtest(NAME ${name}_${short} COMMAND $<TARGET_FILE:${name}> ${arg_LOCALES}
        ENVIRONMENT QT_QPA_PLATFORM=offscreen LC_ALL=${loc})
    endif()
  endforeach()
endfunction()

# The desktop app's setup, clicked through; the window's pixels on Xvfb.
fp_add_gui_test(tst_gui_setup XVFB windowShowsTheTileAndTheItems)
# Issue 13's defects, each on the real widgets; the scale bar's and the toolbar's pixels on Xvfb.
fp_add_gui_test(tst_gui_defects XVFB theToolbarDoesNotJump XVFB_ONLY theScaleBarStaysPutWhilePanning)
# What an operator expects of the app (issue 13); coordinates typed and shown in the comma-decimal locales.
fp_add_gui_test(tst_gui_operator LOCALES placesAreTypedAndPasted)
# Mission > Fetch imagery on the real dialog, with file:// tiles the test writes.
fp_add_gui_test(tst_gui_fetch_imagery)
# The whole job on the shared real tile, under Xvfb.
fp_add_gui_test(tst_gui_clickthrough ONLY_XVFB)
# Planning in the app: the app's files byte for byte the command line's, also in the comma-decimal locales; the
# 3D view's pixels on Xvfb.
fp_add_gui_test(tst_gui_plan CLI XVFB threeDViewRendersTerrainAndPaths XVFB_ONLY comparisonDialogFitsAt1280x800 LOCALES appPlansShowsAndExportsWhatTheCommandLineWrites
                comparisonResultsAreSavedAsTheCommandLineWritesThem)
# Issue 29 in the app: the vehicle's .param file, the export's start time, the worst moment on the map; the
# export dialog's layout again on a real X server, the parameter table in the comma-decimal locales.
fp_add_gui_test(tst_gui_flight CLI XVFB theExportNotesAreNeverDrawnOverTheRowPreview LOCALES aParamFileIsOneUndoableEditAndThePlanIsMadeForIt)
# Issue 32's defects in the app (one numbering, the export dialog, messages in the app's words, the altitude
# datum, the 3D scene after edits, undoable plan edits, the smaller ones); the export dialog's layout on Xvfb.
fp_add_gui_test(tst_gui_issue32 CLI XVFB theThreeDSceneKeepsItsObstaclesAfterEdits)
# Issue 32 items 10 and 11: the Drones panel (the core's rows, selection on the map and profile, a drone's
# waypoint typed or dragged, saved with the mission and reopened, the battery), typed numbers in the comma locales.
fp_add_gui_test(tst_gui_results LOCALES aDronesRowTypedIsUndoableSavedAndReopened)
# Issue 32 item 9: every setting of the mission in the app, each an undoable edit kept on save; numbers typed in the
# comma-decimal locales; every page readable at 1280 x 800 on Xvfb.
fp_add_gui_test(tst_gui_settings XVFB_ONLY everyPageIsReadableAt1280x800 LOCALES eachSettingIsOneUndoableEditAndIsSaved aVehicleParameterIsTypedInItsTable)
# The window at an operator's 1280 x 800 (tools/osbs-walkthrough.sh's defects): the verdict, Mission settings, the
# Formation and Drones tables and the charts' text whole on Xvfb; typed table edits without closeEditor warnings and
# the export's start typed after one click, offscreen too.
fp_add_gui_test(tst_gui_layout XVFB_ONLY theVerdictIsNotCutByTheCursorReadout theMissionSettingsShowTheirRows theFormationTableShowsThreeDrones
                theDronesTableShowsEveryColumn theChartsTextIsNotCut XVFB aTypedTableEditWarnsNothing oneClickOnTheStartTakesTheTypedTime)
