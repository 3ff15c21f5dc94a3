find_package(GTest REQUIRED)
include(GoogleTest)

# Real DEMs are read from ../shared/dems beside the checkout (never committed); tests that need
# them skip with a message when the folder is absent. STP_DEM_DIR in the environment overrides.
set(STP_TEST_DEM_DIR "${PROJECT_SOURCE_DIR}/../shared/dems" CACHE PATH "Folder with the shared real DEMs")

# One test binary per module: stp_add_test_module(<module> <library> <sources...>) builds
# <module>_test against <library>: a core module's test links the core component alone.
function(stp_add_test_module module library)
  add_executable(${module}_test ${ARGN})
  target_link_libraries(${module}_test PRIVATE ${library} GTest::gtest GTest::gtest_main stp_warnings)
  target_include_directories(${module}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${module}_test PRIVATE
    STP_TEST_DEM_DIR="${STP_TEST_DEM_DIR}"
    STP_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(${module}_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

stp_add_test_module(grid safe_terrain_planner::core
  grid/GridGeometryTest.cpp
  grid/ElevationGridTest.cpp
  grid/HeadingTest.cpp
  grid/SyntheticTerrainTest.cpp
)

# --- The stp tool, run as a user runs it: exit codes (0 ok, 2 usage, 3 bad input) and output.
if(TARGET stp)
  function(stp_cli_test name exit_code regex)
    add_test(NAME cli.${name}
      COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp> "-DARGS=${ARGN}" -DEXPECT_EXIT=${exit_code}
              "-DEXPECT_OUTPUT=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStp.cmake)
  endfunction()
  set(_demo ${PROJECT_SOURCE_DIR}/data/demo_alpine.tif)
  stp_cli_test(info_summarises_the_demo_dem 0 "500 x 500 cells.*CH1903\\+ / LV95" info ${_demo})
  stp_cli_test(info_json_is_machine_readable 0 "\"cols\": 500" info ${_demo} --json)
  stp_cli_test(help_lists_the_commands 0 "info.*synth.*surfaces.*plan.*simulate.*render" --help)
  # The CLI's defaults are the library's (README "Defaults"): the help prints them.
  stp_cli_test(plan_help_shows_the_library_defaults 0
    "--budget SECONDS +planning time \\(default 5\\).*--seed N +random seed \\(default 1\\).*--climb-deg DEG +steepest climb \\(default 8.6\\).*--cruise-speed M/S .*\\(default 15\\)"
    plan --help)
  stp_cli_test(render_writes_a_png 0 "wrote .*demo.png" render ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/demo.png)
  stp_cli_test(missing_file_is_a_bad_input 3 "no such file" info ${CMAKE_CURRENT_BINARY_DIR}/missing.tif)
  stp_cli_test(unknown_command_is_a_usage_error 2 "unknown command" frobnicate)
  stp_cli_test(unknown_option_is_a_usage_error 2 "unknown option --bogus" info ${_demo} --bogus)
  stp_cli_test(non_numeric_value_is_a_usage_error 2 "finite number" synth flat --out x.tif --height abc)
  stp_cli_test(plan_finds_a_safe_path_on_the_demo 0 "status: +solved.*margin:" plan ${_demo}
    --start 2600855,1198315,ccw --goal 2603335,1195145 --budget 1 --snap)
  stp_cli_test(plan_refuses_an_unsafe_centre_and_names_the_nearest 3 "nearest valid centre" plan ${_demo}
    --start 2604255,1197495 --goal 2603335,1195145 --budget 1)
  stp_cli_test(plan_rejects_a_malformed_centre 2 "expects X,Y" plan ${_demo} --start 12 --goal 1,2)
  stp_cli_test(synth_tiles_need_a_vrt_name 2 "--out must end in .vrt" synth flat --tile-size 64
    --out ${CMAKE_CURRENT_BINARY_DIR}/tiles.tif)
  stp_cli_test(geographic_crs_is_a_bad_input 3 "geographic" synth flat --crs EPSG:4326
    --out ${CMAKE_CURRENT_BINARY_DIR}/geo.tif)
  stp_cli_test(surfaces_writes_the_layers_and_the_valid_share 0 "valid loiter positions: .*%.*computed in"
    surfaces ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces)
  stp_cli_test(surfaces_paper_mode_is_selectable 0 "map edge ignore, terrain samples, loiter test disk"
    surfaces ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_paper --map-edge ignore --terrain samples
    --loiter-test disk)
  stp_cli_test(surfaces_min_clearance_above_max_is_a_bad_input 3 "must be below the maximum clearance"
    surfaces ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_bad --min-clearance 150)
  stp_cli_test(surfaces_unknown_map_edge_is_a_usage_error 2 "--map-edge expects forbid or ignore"
    surfaces ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_bad --map-edge maybe)
  # Tiled layers: one tile alone (a batch engine's job), then the rest, skipping the finished one.
  set(_tiled ${CMAKE_CURRENT_BINARY_DIR}/surfaces_tiled)
  add_test(NAME cli.setup_surfaces_tiled COMMAND ${CMAKE_COMMAND} -E rm -rf ${_tiled})
  stp_cli_test(surfaces_one_tile_alone 0 "3 x 3 tiles of 200 cells, halo 17 cells.*computed 1 tile.*1 of 9 tiles done"
    surfaces ${_demo} --out ${_tiled} --tile-size 200 --tile 2,1)
  stp_cli_test(surfaces_tiled_resumes_and_writes_the_mosaics 0
    "computed 8 tile.*skipped 1 finished tile.*all 9 tiles done; mosaics .*vrt written"
    surfaces ${_demo} --out ${_tiled} --tile-size 200 --threads 2)
  set_tests_properties(cli.setup_surfaces_tiled PROPERTIES FIXTURES_SETUP surfaces_tiled_clean)
  set_tests_properties(cli.surfaces_one_tile_alone PROPERTIES FIXTURES_REQUIRED surfaces_tiled_clean
    FIXTURES_SETUP surfaces_tiled_one)
  set_tests_properties(cli.surfaces_tiled_resumes_and_writes_the_mosaics PROPERTIES
    FIXTURES_REQUIRED surfaces_tiled_one FIXTURES_SETUP surfaces_tiled_all)
  # A worker killed before its rename leaves no tile folder: the next run computes that tile only.
  add_test(NAME cli.setup_surfaces_tiled_lose_a_tile COMMAND ${CMAKE_COMMAND} -E rm -rf ${_tiled}/tiles/1_1)
  stp_cli_test(surfaces_tiled_recomputes_only_a_lost_tile 0
    "computed 1 tile.*skipped 8 finished tile.*all 9 tiles done" surfaces ${_demo} --out ${_tiled} --tile-size 200)
  set_tests_properties(cli.setup_surfaces_tiled_lose_a_tile PROPERTIES FIXTURES_REQUIRED surfaces_tiled_all
    FIXTURES_SETUP surfaces_tiled_lost)
  set_tests_properties(cli.surfaces_tiled_recomputes_only_a_lost_tile PROPERTIES FIXTURES_REQUIRED surfaces_tiled_lost)
  stp_cli_test(surfaces_tile_outside_the_grid_is_a_usage_error 2 "outside the 3 x 3 tile grid"
    surfaces ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_bad --tile-size 200 --tile 3,0)
  stp_cli_test(surfaces_tile_needs_a_tile_size 2 "--tile I,J needs --tile-size N"
    surfaces ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_bad --tile 0,0)

  # stp plan --out: the files scripts rely on, the datum labels and refusals.
  set(_plan_files "path.json;path.csv;path.geojson;path.kml;mission.plan;mission.waypoints;map.png;profile.png;summary.json")
  set(_plan_query ${_demo} --start 2600855,1198315,ccw --goal 2603335,1195145 --budget 1 --snap)
  add_test(NAME cli.plan_out_writes_exactly_the_mission_files
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp> "-DARGS=plan;${_plan_query};--out;${CMAKE_CURRENT_BINARY_DIR}/plan_out"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=status: +solved.*clearance: .* m above the terrain.*heights: +DEM heights"
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/plan_out "-DEXPECT_FILES=${_plan_files}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStpAndCheckFiles.cmake)
  set_tests_properties(cli.plan_out_writes_exactly_the_mission_files PROPERTIES FIXTURES_SETUP plan_out)

  # stp simulate flies what stp plan wrote (path.json), as a user runs it.
  set(_plan_out ${CMAKE_CURRENT_BINARY_DIR}/plan_out)
  add_test(NAME cli.simulate_flies_the_plan_and_writes_the_flight_files
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp>
            "-DARGS=simulate;${_plan_out};--out;${CMAKE_CURRENT_BINARY_DIR}/simulate_out"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=tracking: +cross-track <= .*stayed in the band all the way"
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/simulate_out
            "-DEXPECT_FILES=flight.csv;flight.png;flight_profile.png"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStpAndCheckFiles.cmake)
  stp_cli_test(simulate_json_reports_the_errors_and_the_band 0
    "max_cross_track_on_path_m.: [0-9].*min_margin_to_min_surface_m.: [0-9].*stayed_in_band.: (true|false)"
    simulate ${_plan_out}/path.json --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_json --wind-speed 4
    --wind-from-deg 225 --gust-sigma 1 --seed 7 --json)
  stp_cli_test(simulate_refuses_a_wind_at_the_airspeed 3 "must be below the airspeed"
    simulate ${_plan_out} --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad --wind-speed 15)
  stp_cli_test(simulate_refuses_a_negative_gust_sigma 2 "--gust-sigma must be >= 0"
    simulate ${_plan_out} --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad --gust-sigma -1)
  stp_cli_test(simulate_refuses_a_wind_that_is_not_a_number 2 "--wind-speed expects a finite number"
    simulate ${_plan_out} --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad --wind-speed nan)
  stp_cli_test(simulate_refuses_another_grid 3 "is not the grid .* was planned on"
    simulate ${_plan_out} --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad --dem ${CMAKE_CURRENT_BINARY_DIR}/other_grid.tif)
  # --mission flies mission.plan's waypoints (at the tolerance it records) with the chord follower.
  add_test(NAME cli.simulate_mission_flies_the_exported_waypoints_within_the_bound_in_the_band
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp>
            "-DARGS=simulate;${_plan_out};--mission;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate_mission"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=mission: +[0-9]+ waypoints at a waypoint tolerance of 2.00 m \\(from .*mission.plan\\).*planned path: the flown track within [0-9.]+ m.*stayed in the band all the way"
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/simulate_mission
            "-DEXPECT_FILES=flight.csv;flight.png;flight_profile.png"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStpAndCheckFiles.cmake)
  stp_cli_test(simulate_mission_json_says_mission_and_the_tolerance 0
    "flown.: .mission.*waypoint_tolerance_m.: 2.0.*waypoint_tolerance_from.: .--waypoint-tolerance.*max_distance_to_planned_path_m.: [0-9]"
    simulate ${_plan_out} --mission --waypoint-tolerance 2 --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_mission_json --json)
  stp_cli_test(simulate_waypoint_tolerance_needs_mission 2 "--waypoint-tolerance needs --mission"
    simulate ${_plan_out} --waypoint-tolerance 2 --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad)
  stp_cli_test(simulate_mission_refuses_a_non_positive_tolerance 2 "--waypoint-tolerance must be positive"
    simulate ${_plan_out} --mission --waypoint-tolerance 0 --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad)
  # A folder whose mission.plan is not the one of its path.json, and one whose mission.plan stp
  # did not write: --mission refuses both rather than fly other waypoints than the file holds.
  set(_other_mission ${CMAKE_CURRENT_BINARY_DIR}/mission_of_another_plan)
  set(_foreign_mission ${CMAKE_CURRENT_BINARY_DIR}/mission_of_another_tool)
  file(WRITE ${_other_mission}/mission.plan
       "{\"mission\": {\"items\": [{\"command\": 16}, {\"command\": 17}]}, \"stp\": {\"waypoint_tolerance_m\": 2}}\n")
  file(WRITE ${_foreign_mission}/mission.plan "{\"fileType\": \"Plan\", \"mission\": {\"items\": []}}\n")
  add_test(NAME cli.setup_mission_of_another_plan
    COMMAND ${CMAKE_COMMAND} -E copy ${_plan_out}/path.json ${_other_mission})
  add_test(NAME cli.setup_mission_of_another_tool
    COMMAND ${CMAKE_COMMAND} -E copy ${_plan_out}/path.json ${_foreign_mission})
  set_tests_properties(cli.setup_mission_of_another_plan cli.setup_mission_of_another_tool PROPERTIES
    FIXTURES_REQUIRED plan_out FIXTURES_SETUP missions_beside)
  stp_cli_test(simulate_mission_refuses_a_mission_plan_of_another_plan 3
    "holds 1 waypoints, but the band-safe waypoints of .* are [0-9]+: the folder's files are not of one plan"
    simulate ${_other_mission} --mission --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad)
  stp_cli_test(simulate_mission_refuses_a_mission_plan_stp_did_not_write 3
    "is not a mission stp plan wrote .*give the waypoint tolerance with --waypoint-tolerance"
    simulate ${_foreign_mission} --mission --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad)
  set_tests_properties(cli.simulate_mission_refuses_a_mission_plan_of_another_plan
    cli.simulate_mission_refuses_a_mission_plan_stp_did_not_write PROPERTIES FIXTURES_REQUIRED missions_beside)
  set_tests_properties(cli.simulate_flies_the_plan_and_writes_the_flight_files
    cli.simulate_json_reports_the_errors_and_the_band cli.simulate_refuses_a_wind_at_the_airspeed
    cli.simulate_refuses_a_negative_gust_sigma cli.simulate_refuses_a_wind_that_is_not_a_number
    cli.simulate_refuses_another_grid
    cli.simulate_mission_flies_the_exported_waypoints_within_the_bound_in_the_band
    cli.simulate_mission_json_says_mission_and_the_tolerance cli.simulate_waypoint_tolerance_needs_mission
    cli.simulate_mission_refuses_a_non_positive_tolerance PROPERTIES FIXTURES_REQUIRED plan_out)
  add_test(NAME cli.setup_other_grid COMMAND $<TARGET_FILE:stp> synth flat --cols 50 --rows 40
    --out ${CMAKE_CURRENT_BINARY_DIR}/other_grid.tif)
  set_tests_properties(cli.setup_other_grid PROPERTIES FIXTURES_SETUP other_grid)
  set_tests_properties(cli.simulate_refuses_another_grid PROPERTIES FIXTURES_REQUIRED "plan_out;other_grid")
  stp_cli_test(simulate_refuses_a_folder_without_a_path_file 3 "holds no path.json"
    simulate ${CMAKE_CURRENT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_bad)

  # The files of stp plan --out read back through the library: path.json is the planned path.
  stp_add_test_module(cli safe_terrain_planner::safe_terrain_planner cli/PlanOutputTest.cpp cli/SurfacesTilesTest.cpp
                      cli/SynthTilesTest.cpp cli/InfoTest.cpp cli/ReprojectCliTest.cpp)
  add_dependencies(cli_test stp)
  target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_test PRIVATE STP_EXE="$<TARGET_FILE:stp>"
                                              STP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  stp_cli_test(plan_json_summary_reports_the_clearance_and_time_to_first_path 0
    "time_to_first_solution_s.: [0-9].*min_height_above_terrain_m.: [0-9]" plan ${_plan_query} --json)
  stp_cli_test(plan_refuses_a_height_conversion_from_an_undeclared_datum 3 "does not declare"
    plan ${_plan_query} --out ${CMAKE_CURRENT_BINARY_DIR}/plan_refused --vertical-datum egm96)
  stp_cli_test(plan_converts_declared_egm96_heights_to_the_ellipsoid 0 "heights: +WGS 84 ellipsoidal height"
    plan ${_plan_query} --out ${CMAKE_CURRENT_BINARY_DIR}/plan_ellipsoid --vertical-datum ellipsoid
    --dem-vertical-crs EPSG:5773)
  stp_cli_test(plan_unknown_vertical_datum_is_a_usage_error 2 "--vertical-datum expects dem, egm96 or ellipsoid"
    plan ${_plan_query} --out ${CMAKE_CURRENT_BINARY_DIR}/plan_bad --vertical-datum msl)
  stp_cli_test(plan_unknown_planner_is_a_usage_error 2
    "--planner expects rrtstar, rrtstar-unseeded, rrtconnect or rrt, got 'prm'" plan ${_plan_query} --planner prm)
  # Wind-aware limits and the tracking margin: derived, used and reported; bad values refused.
  stp_cli_test(plan_derives_and_reports_the_wind_aware_limits_and_keeps_the_tracking_margin 0
    "limits: +turn radius 77.04 m, climb 5.61 deg, descent 5.61 deg, loiter radius 77.04 m.*wind-aware: +airspeed 15.00 m/s, bank <= 35.00 deg.*wind <= 8.00 m/s.*tracking: +planned in the band shrunk by 10.0 m.*margin: +>= [1-9][0-9]+[.][0-9] m above D-, >= [1-9][0-9]+[.][0-9] m below D[+]"
    plan ${_plan_query} --airspeed 15 --max-bank-deg 35 --wind-max 8 --tracking-margin 10)
  stp_cli_test(plan_json_reports_the_wind_aware_limits 0
    "start.: [{][^}]*radius.: 77.038[^}]*[}].*tracking_margin_m.: 10.0.*wind_aware_limits.: [{][^}]*max_wind_mps.: 8.0[^}]*turn_radius_m.: 77.038"
    plan ${_plan_query} --wind-max 8 --tracking-margin 10 --json)
  stp_cli_test(plan_takes_a_more_conservative_turn_radius_and_loiter_radius 0
    "limits: +turn radius 90.00 m, climb 5.61 deg, descent 5.61 deg, loiter radius 100.00 m.*minimum radius 77.04 m"
    plan ${_plan_query} --wind-max 8 --turn-radius 90 --loiter-radius 100)
  stp_cli_test(plan_refuses_a_turn_radius_below_the_wind_aware_minimum 3
    "--turn-radius 60.00 m is below the wind-aware minimum 77.04 m" plan ${_plan_query} --wind-max 8 --turn-radius 60)
  stp_cli_test(plan_refuses_a_loiter_radius_below_the_wind_aware_minimum 3
    "--loiter-radius 70.00 m is below the wind-aware minimum 77.04 m" plan ${_plan_query} --wind-max 8 --loiter-radius 70)
  stp_cli_test(plan_wind_at_the_airspeed_is_a_bad_input 3 "wind bound 12.00 m/s must be below the airspeed 12.00 m/s"
    plan ${_plan_query} --airspeed 12 --wind-max 12)
  stp_cli_test(plan_bank_of_90_degrees_is_a_bad_input 3 "bank limit .* must lie in [(]0, pi/2[)]"
    plan ${_plan_query} --max-bank-deg 90)
  stp_cli_test(plan_nan_wind_is_a_usage_error 2 "--wind-max expects a finite number, got 'nan'"
    plan ${_plan_query} --wind-max nan)
  stp_cli_test(plan_negative_tracking_margin_is_a_bad_input 3 "--tracking-margin must be >= 0 m, got -1"
    plan ${_plan_query} --tracking-margin -1)
  stp_cli_test(plan_tracking_margin_wider_than_the_loiter_band_is_refused 3
    "does not fit in the band.*in the band shrunk by the tracking margin of 40.00 m" plan ${_plan_query} --tracking-margin 40)
  add_test(NAME cli.plan_without_wind_options_reports_as_before
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp> "-DARGS=plan;${_plan_query};--json" -DEXPECT_EXIT=0
            "-DEXPECT_OUTPUT=radius.: 66.67" "-DREJECT_OUTPUT=wind|tracking|turn_radius"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStp.cmake)
  stp_cli_test(plan_shows_a_progress_bar_on_request 0 "planning \\[#+ *\\] [0-9]+%"
    plan ${_demo} --start 2600855,1198315,ccw --goal 2603335,1195145 --budget 1.6 --snap --progress)
  # Windows and VRT mosaics. The mosaic declares 20000 x 20000 cells of 10 m (more than the read
  # cap of 2^28) and holds the demo DEM; the rest is nodata. stp plan reads only the window its
  # start and goal need.
  set(_mosaic ${CMAKE_CURRENT_BINARY_DIR}/huge_mosaic.vrt)
  file(WRITE ${_mosaic} "<VRTDataset rasterXSize=\"20000\" rasterYSize=\"20000\"><SRS>EPSG:2056</SRS>
<GeoTransform>2500000, 10, 0, 1300000, 0, -10</GeoTransform>
<VRTRasterBand dataType=\"Float32\" band=\"1\"><NoDataValue>-9999</NoDataValue><SimpleSource>
<SourceFilename relativeToVRT=\"0\">${_demo}</SourceFilename><SourceBand>1</SourceBand>
<SrcRect xOff=\"0\" yOff=\"0\" xSize=\"500\" ySize=\"500\"/><DstRect xOff=\"10000\" yOff=\"10000\" xSize=\"500\" ySize=\"500\"/>
</SimpleSource></VRTRasterBand></VRTDataset>\n")
  set(_mosaic_query ${_mosaic} --start 2600855,1198315,ccw --goal 2603335,1195145 --budget 1 --snap)
  stp_cli_test(info_summarises_the_window_of_a_mosaic 0
    "size: +500 x 500 cells .*extent: +x 2600000.00 .. 2605000.00, y 1195000.00 .. 1200000.00 m"
    info ${_mosaic} --allow-vrt --window 2600000,1195000,2605000,1200000)
  stp_cli_test(plan_refuses_a_vrt_unless_allowed 3 "a VRT raster.*--allow-vrt" plan ${_mosaic_query})
  stp_cli_test(plan_chooses_and_reports_the_window_of_a_dem_too_large_to_read_whole 0
    "window: +2598530.0,1192820.0,2605660.0,1200640.0 read [(]713 x 782 cells of the raster's 20000 x 20000 cells[)]: the raster's 400000000 cells exceed the read cap of 268435456[;] chosen around the start and goal circles [(]R 66.7 m[)] [+] 2012.4 m for detours [+] 236.7 m of layer halo.*status: +solved"
    plan ${_mosaic_query} --allow-vrt)
  stp_cli_test(plan_json_reports_the_window_it_chose 0
    "\"window\": [{][^}]*\"cols\": 713,[^}]*\"raster_cols\": 20000,[^}]*\"chosen\": true"
    plan ${_mosaic_query} --allow-vrt --json)
  stp_cli_test(plan_reads_the_window_asked_for 0
    "window: +2600500.0,1195000.0,2604000.0,1198800.0 read [(]350 x 380 cells of the raster's 500 x 500 cells[)]: asked for with --window.*status: +solved"
    plan ${_plan_query} --window 2600500,1194500,2604000,1198800)
  # A path planned on a window is simulated on the same window of the DEM path.json names.
  add_test(NAME cli.plan_on_a_window_writes_the_mission_files
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp>
            "-DARGS=plan;${_plan_query};--window;2600500,1194500,2604000,1198800;--out;${CMAKE_CURRENT_BINARY_DIR}/plan_window_out"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=window: .*status: +solved" -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/plan_window_out
            "-DEXPECT_FILES=${_plan_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStpAndCheckFiles.cmake)
  set_tests_properties(cli.plan_on_a_window_writes_the_mission_files PROPERTIES FIXTURES_SETUP plan_window_out)
  stp_cli_test(simulate_flies_a_path_planned_on_a_window_on_that_window 0 "stayed in the band all the way"
    simulate ${CMAKE_CURRENT_BINARY_DIR}/plan_window_out --out ${CMAKE_CURRENT_BINARY_DIR}/simulate_window_out)
  set_tests_properties(cli.simulate_flies_a_path_planned_on_a_window_on_that_window
    PROPERTIES FIXTURES_REQUIRED plan_window_out)
  add_test(NAME cli.plan_of_a_dem_read_whole_reports_no_window
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp> "-DARGS=plan;${_plan_query}" -DEXPECT_EXIT=0
            "-DEXPECT_OUTPUT=status: +solved" "-DREJECT_OUTPUT=window" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunStp.cmake)
  stp_cli_test(plan_window_of_nan_is_a_usage_error 2 "--window XMIN expects a finite number, got 'nan'"
    plan ${_plan_query} --window nan,1195000,2604000,1198800)
  stp_cli_test(plan_reversed_window_is_a_usage_error 2 "--window expects XMIN < XMAX and YMIN < YMAX"
    plan ${_plan_query} --window 2604000,1195000,2600500,1198800)
  stp_cli_test(plan_window_of_three_numbers_is_a_usage_error 2 "--window expects XMIN,YMIN,XMAX,YMAX"
    plan ${_plan_query} --window 2600500,1195000,2604000)
  stp_cli_test(plan_window_off_the_map_is_a_bad_input 3 "off-map: the window 0,0,1000,1000 shares no cell"
    plan ${_plan_query} --window 0,0,1000,1000)
  stp_cli_test(plan_window_margin_with_a_window_is_a_usage_error 2 "cannot be combined with --window"
    plan ${_plan_query} --window 2600500,1195000,2604000,1198800 --window-margin 100)
  stp_cli_test(plan_negative_window_margin_is_a_usage_error 2 "--window-margin must be >= 0"
    plan ${_plan_query} --window-margin -5)
  stp_cli_test(surfaces_computes_the_layers_of_a_window 0
    "500 x 400 cells of 10.00 m, the window 2600000.0,1196000.0,2605000.0,1200000.0[)].*valid loiter positions"
    surfaces ${_demo} --window 2599000,1196000,2606000,1201000 --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_window)
  stp_cli_test(surfaces_of_a_window_refuse_the_papers_map_edge 2 "--map-edge ignore cannot be combined with --window"
    surfaces ${_demo} --window 2599000,1196000,2606000,1201000 --map-edge ignore --out ${CMAKE_CURRENT_BINARY_DIR}/x)
  stp_cli_test(surfaces_refuse_a_vrt_too_large_to_read_whole 3 "20000 x 20000 cells.*maxCells.*read a window"
    surfaces ${_mosaic} --allow-vrt --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_mosaic)
  # Tiled, each tile reads only its window: one tile of the mosaic too large to read whole is
  # computed alone, over the demo DEM's data or over the nodata around it (in fresh folders: a
  # finished tile would be skipped).
  add_test(NAME cli.setup_surfaces_mosaic_tiles COMMAND ${CMAKE_COMMAND} -E rm -rf
    ${CMAKE_CURRENT_BINARY_DIR}/surfaces_mosaic_tiles ${CMAKE_CURRENT_BINARY_DIR}/surfaces_mosaic_gap)
  set_tests_properties(cli.setup_surfaces_mosaic_tiles PROPERTIES FIXTURES_SETUP surfaces_mosaic_clean)
  stp_cli_test(surfaces_one_tile_of_a_mosaic_too_large_to_read_whole 0
    "40 x 40 tiles of 500 cells, halo 17 cells.*computed 1 tile[(]s[)] [(][1-9][0-9]* valid loiter positions[)].*1 of 1600 tiles done"
    surfaces ${_mosaic} --allow-vrt --tile-size 500 --tile 20,20 --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_mosaic_tiles)
  stp_cli_test(surfaces_one_tile_over_the_nodata_of_a_mosaic 0
    "computed 1 tile[(]s[)] [(]0 valid loiter positions[)]"
    surfaces ${_mosaic} --allow-vrt --tile-size 500 --tile 3,3 --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_mosaic_gap)
  set_tests_properties(cli.surfaces_one_tile_of_a_mosaic_too_large_to_read_whole
    cli.surfaces_one_tile_over_the_nodata_of_a_mosaic PROPERTIES FIXTURES_REQUIRED surfaces_mosaic_clean)
  # An output path that cannot be written is refused before the DEM is even read (so before any
  # planning budget is spent): the missing DEM would be the error otherwise.
  stp_cli_test(plan_refuses_an_output_folder_it_cannot_create_before_loading 3
    "cannot write the output folder '/dev/null/x': '/dev/null' is not a folder"
    plan ${CMAKE_CURRENT_BINARY_DIR}/missing.tif --start 1,2 --goal 3,4 --out /dev/null/x)
  stp_cli_test(surfaces_refuses_an_output_folder_it_cannot_create_before_loading 3
    "cannot write the output folder '/dev/null/x'" surfaces ${CMAKE_CURRENT_BINARY_DIR}/missing.tif --out /dev/null/x)
  stp_cli_test(render_refuses_a_file_in_a_folder_that_does_not_exist 3
    "cannot write '/dev/null/x/map.png'" render ${CMAKE_CURRENT_BINARY_DIR}/missing.tif --out /dev/null/x/map.png)
  stp_cli_test(render_refuses_to_write_over_a_folder 3 "it is a folder"
    render ${CMAKE_CURRENT_BINARY_DIR}/missing.tif --out ${CMAKE_CURRENT_BINARY_DIR})
  # A DEM without any known height (every cell the tagged nodata value), made by GDAL's own tool.
  find_program(STP_GDAL_CREATE gdal_create)
  if(STP_GDAL_CREATE)
    set(_unknown_dem ${CMAKE_CURRENT_BINARY_DIR}/all_nodata.tif)
    add_test(NAME cli.setup_all_nodata_dem
      COMMAND ${STP_GDAL_CREATE} -q -of GTiff -outsize 40 30 -bands 1 -ot Float32 -burn -9999 -a_nodata -9999
              -a_srs EPSG:2056 -a_ullr 2600000 1200300 2600400 1200000 ${_unknown_dem})
    set_tests_properties(cli.setup_all_nodata_dem PROPERTIES FIXTURES_SETUP all_nodata_dem)
    stp_cli_test(surfaces_refuses_a_dem_without_any_known_height 3
      "all_nodata.tif': none of its 1200 cells has a known height" surfaces ${_unknown_dem}
      --out ${CMAKE_CURRENT_BINARY_DIR}/surfaces_unknown)
    stp_cli_test(plan_refuses_a_dem_without_any_known_height 3
      "all_nodata.tif': none of its 1200 cells has a known height" plan ${_unknown_dem}
      --start 100,100 --goal -100,-100 --relative --snap)
    set_tests_properties(cli.surfaces_refuses_a_dem_without_any_known_height
      cli.plan_refuses_a_dem_without_any_known_height PROPERTIES FIXTURES_REQUIRED all_nodata_dem)
  endif()
  stp_cli_test(render_draws_the_valid_loiter_map 0 "wrote .*demo_loiter.png.*valid loiter centres [0-9.]+ %"
    render ${_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/demo_loiter.png)

  # data/ is generated by the project: the committed demo DEM must come out of its documented
  # command bit for bit (see data/README.md).
  add_test(NAME data.demo_dem_regenerates_bit_for_bit
    COMMAND ${CMAKE_COMMAND} -DSTP=$<TARGET_FILE:stp> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo_alpine.tif
            -DREFERENCE=${_demo} -P ${PROJECT_SOURCE_DIR}/data/regenerate.cmake)
endif()

# stp serve (src/cli/serve): its API against a server the test starts on a free loopback port,
# and the page in headless Chromium (skipped, with the reason, where Chromium cannot start).
if(TARGET stp_serve)
  stp_add_test_module(serve stp_serve serve/ServeApiTest.cpp)
  # GDAL: the test reads the layer images back.
  target_link_libraries(serve_test PRIVATE PkgConfig::CPP_HTTPLIB GDAL::GDAL)
  target_compile_definitions(serve_test PRIVATE STP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # Debian's python3, for which python3-selenium is installed (another python3 may come first on PATH).
  find_program(STP_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(STP_SYSTEM_PYTHON3 AND TARGET stp)
    add_test(NAME serve.page_plans_a_path_in_headless_chromium
      COMMAND ${STP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/serve/page_test.py $<TARGET_FILE:stp>
              ${PROJECT_SOURCE_DIR}/data/demo_alpine.tif ${CMAKE_CURRENT_BINARY_DIR}/serve_page.png
              2600855,1198315 2603335,1195145 1 2604255,1197495)
    set_tests_properties(serve.page_plans_a_path_in_headless_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
    add_test(NAME serve.process_warns_off_loopback_and_stops_on_signals
      COMMAND ${STP_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/serve/process_test.py $<TARGET_FILE:stp>
              ${PROJECT_SOURCE_DIR}/data/demo_alpine.tif)
    set_tests_properties(serve.process_warns_off_loopback_and_stops_on_signals PROPERTIES TIMEOUT 60)
  endif()
  if(TARGET stp)
    stp_cli_test(serve_needs_a_dem 2 "expected exactly one DEM file" serve)
    stp_cli_test(serve_refuses_a_port_out_of_range 2 "--port expects a whole number in \\[0, 65535\\]"
      serve ${_demo} --port 70000)
    stp_cli_test(serve_refuses_a_missing_dem 3 "no such file" serve ${CMAKE_CURRENT_BINARY_DIR}/missing.tif)
    stp_cli_test(serve_refuses_an_address_it_cannot_listen_on 3 "cannot listen on 203.0.113.7:0"
      serve ${_demo} --port 0 --bind 203.0.113.7)
    stp_cli_test(serve_refuses_a_zero_budget_cap 2 "--max-budget must be positive" serve ${_demo} --max-budget 0)
    stp_cli_test(serve_refuses_a_reversed_window 2 "--window expects XMIN < XMAX and YMIN < YMAX"
      serve ${_demo} --window 2604000,1195000,2600500,1198800)
  endif()
endif()

# Pictures (src/cli/render): the tool's own code, built with it.
if(TARGET stp_render)
  stp_add_test_module(render stp_render render/ImageTest.cpp render/MissionPicturesTest.cpp)
  target_link_libraries(render_test PRIVATE GDAL::GDAL)
endif()

stp_add_test_module(safety safe_terrain_planner::core
  safety/BandCertifierTest.cpp
  safety/LoiterTest.cpp
  safety/LoiterPlacementTest.cpp
  safety/PathAuditTest.cpp
  safety/MissionWaypointsTest.cpp
)

stp_add_test_module(planner safe_terrain_planner::safe_terrain_planner
  planner/SafePlannerTest.cpp
  planner/PlannerPropertyTest.cpp
  planner/PathShortcutTest.cpp
  planner/BandCorridorTest.cpp
  planner/SolutionKeeperTest.cpp
  planner/TrackingMarginTest.cpp
  planner/QueryBoundMotionValidatorTest.cpp
)
# PathShortcutTest, BandCorridorTest, SolutionKeeperTest and QueryBoundMotionValidatorTest reach private headers of src/planner.
target_include_directories(planner_test PRIVATE "${PROJECT_SOURCE_DIR}/src")

stp_add_test_module(path safe_terrain_planner::core path/FlightPathTest.cpp path/PathSamplesTest.cpp)

# The Dubins tests cross-check against OMPL's own DubinsStateSpace.
stp_add_test_module(dubins safe_terrain_planner::safe_terrain_planner
  dubins/FastTrigTest.cpp
  dubins/DubinsWordsTest.cpp
  dubins/DubinsPathTest.cpp
  dubins/DubinsAirplaneTest.cpp
)
# FastTrigTest, DubinsWordsTest and DubinsAirplaneTest reach the private kernels of src/dubins/detail.
target_include_directories(dubins_test PRIVATE "${PROJECT_SOURCE_DIR}/src")

# The surfaces tests read the shared DEMs and write layers back through GDAL.
stp_add_test_module(surfaces safe_terrain_planner::safe_terrain_planner
  surfaces/OffsetSurfaceTest.cpp
  surfaces/HorizontalOffsetTest.cpp
  surfaces/ConservativeTerrainTest.cpp
  surfaces/SafetyMapTest.cpp
  surfaces/SafetyTilingTest.cpp
)
# The same kernels without the run-time AVX2 path (baseline x86-64 / SSE2), for bit-identical results.
add_test(NAME surfaces_test.baseline_kernels
  COMMAND surfaces_test --gtest_filter=OffsetSurface.*:HorizontalOffset.*:ConservativeTerrain.*:SafetyMap.*:SafetyTiling.*)
set_tests_properties(surfaces_test.baseline_kernels PROPERTIES ENVIRONMENT STP_BASELINE_KERNELS=1 TIMEOUT 600)

stp_add_test_module(ompl safe_terrain_planner::safe_terrain_planner
  ompl/DubinsAirplaneStateSpaceTest.cpp
  ompl/PlannerIntegrationTest.cpp
  ompl/NearestNeighborsDubinsTest.cpp
  ompl/BandStateSamplerTest.cpp
)

# The follower flies planned paths over the demo and shared DEMs.
stp_add_test_module(tracking safe_terrain_planner::safe_terrain_planner
  tracking/PathTrackerTest.cpp
  tracking/FollowerTest.cpp
)
target_compile_definitions(tracking_test PRIVATE STP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The simulator against closed forms (aircraft, wind, the guidance law) and in closed loop: the
# core alone.
stp_add_test_module(sim safe_terrain_planner::core
  sim/FixedWingModelTest.cpp
  sim/WindModelTest.cpp
  sim/PathGuidanceTest.cpp
  sim/FlightSimulationTest.cpp
  sim/FlightBandAuditTest.cpp
  sim/WindAwareLimitsTest.cpp
  sim/MissionFlightTest.cpp
)

stp_add_test_module(io safe_terrain_planner::safe_terrain_planner
  io/GeoTiffTest.cpp
  io/RasterWindowTest.cpp
  io/GeodeticTransformTest.cpp
  io/MissionExportTest.cpp
  io/RealDemMissionTest.cpp
  io/PathFileTest.cpp
  io/SafetyTileFilesTest.cpp
  io/ReprojectionTest.cpp
)
# The io tests write hostile rasters with GDAL directly (tests/support/RasterFixtures.hpp) and read
# the exports back with GDAL/OGR, as QGIS does.
target_link_libraries(io_test PRIVATE GDAL::GDAL)
# The path-file tests edit written files with nlohmann-json to make malformed ones.
target_link_libraries(io_test PRIVATE nlohmann_json::nlohmann_json)

# The facade hides OMPL and GDAL: the umbrella header compiles with only the project's include
# directories and the core's public Eigen (header-only) on the path.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/umbrella_header.cpp "#include <stp/stp.hpp>\nint main() { return 0; }\n")
add_test(NAME package.umbrella_header_needs_no_ompl_or_gdal
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                 -I${PROJECT_BINARY_DIR}/include
                 "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
                 ${CMAKE_CURRENT_BINARY_DIR}/umbrella_header.cpp
         COMMAND_EXPAND_LISTS)
# The components' includes run one way (core <- io, core <- ompl <- planner <- cli), and the check
# itself refuses each kind of violation.
add_test(NAME package.includes_run_down_the_components
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/CheckLayering.cmake)
add_test(NAME package.layering_check_refuses_violations
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/package/CheckLayering.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering_selftest -P ${CMAKE_CURRENT_SOURCE_DIR}/package/LayeringSelfTest.cmake)
# The header-only part of the core compiles and links with the include directories alone.
add_test(NAME package.header_only_core_needs_no_library
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include
                 ${PROJECT_SOURCE_DIR}/examples/header_only/main.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/header_only)

# Reliability: hostile input through the planner, parameter validation, determinism.
stp_add_test_module(reliability safe_terrain_planner::safe_terrain_planner
  reliability/HostileInputTest.cpp
)
# Determinism has its own main(): it runs the same binary as a child process in a mode that is no test.
add_executable(determinism_test reliability/DeterminismTest.cpp)
target_link_libraries(determinism_test PRIVATE safe_terrain_planner GTest::gtest stp_warnings)
target_include_directories(determinism_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/src")
target_compile_definitions(determinism_test PRIVATE
  STP_TEST_DEM_DIR="${STP_TEST_DEM_DIR}"
  STP_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(determinism_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Long plan/clear run (LeakSanitizer under .ci/sanitize). ASan's quarantine of freed blocks
# counts as resident memory: a small one keeps the RSS growth measurable under ASan too.
add_executable(longrun_test reliability/LongRunTest.cpp)
target_link_libraries(longrun_test PRIVATE safe_terrain_planner::safe_terrain_planner GTest::gtest GTest::gtest_main stp_warnings)
target_include_directories(longrun_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(longrun_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=16")

# Several planners over one shared SafetyMap at once (ThreadSanitizer in .ci/tsan).
stp_add_test_module(concurrency safe_terrain_planner::safe_terrain_planner concurrency/SharedMapConcurrencyTest.cpp)
