# The report front end (web/src) is bundled by esbuild (npm, web/package-lock.json) at build time
# and compiled into seatsim_report as report_bundle.cpp, so seatsim writes report.html with no
# file at run time. node_modules comes from `npm ci` in tools/deps.sh (run by `make build`).
find_program(SEATSIM_NODE node)
if(NOT SEATSIM_NODE)
  message(FATAL_ERROR "node not found: the report bundle needs Node.js (run bash tools/deps.sh)")
endif()
set(web_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(web_stamp ${web_dir}/node_modules/.package-lock.json)  # written by npm ci / npm install
if(NOT EXISTS ${web_stamp})
  message(FATAL_ERROR "web/node_modules is missing: run `bash tools/deps.sh` (it runs npm ci in web/)")
endif()

file(GLOB_RECURSE web_srcs CONFIGURE_DEPENDS ${web_dir}/src/*.js ${web_dir}/src/*.css)
set(bundle_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_bundle.cpp)
set(sweep_bundle_cpp ${CMAKE_CURRENT_BINARY_DIR}/sweep_bundle.cpp)  # the sweep report (src/sweep.js)
add_custom_command(
  OUTPUT ${bundle_cpp} ${sweep_bundle_cpp}
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/report_bundle.js ${CMAKE_CURRENT_BINARY_DIR}/report_bundle.css
             ${CMAKE_CURRENT_BINARY_DIR}/sweep_bundle.js ${CMAKE_CURRENT_BINARY_DIR}/sweep_bundle.css
  COMMAND ${SEATSIM_NODE} ${web_dir}/build.mjs ${CMAKE_CURRENT_BINARY_DIR}
  # build.mjs leaves an unchanged file alone; touch so the rule is not rerun every build.
  COMMAND ${CMAKE_COMMAND} -E touch_nocreate ${bundle_cpp} ${sweep_bundle_cpp}
  WORKING_DIRECTORY ${web_dir}
  DEPENDS ${web_srcs} ${web_dir}/build.mjs ${web_dir}/package-lock.json ${web_stamp}
  COMMENT "Bundling the report front end (esbuild, minified)"
  VERBATIM)
add_library(seatsim_report_bundle STATIC ${bundle_cpp})
target_include_directories(seatsim_report_bundle PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(seatsim_report PUBLIC seatsim_report_bundle)
add_library(seatsim_sweep_bundle STATIC ${sweep_bundle_cpp})
target_include_directories(seatsim_sweep_bundle PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(seatsim_sweep PUBLIC seatsim_sweep_bundle)

if(SEATSIM_TESTS)
  enable_testing()
  # The browser test: a real headless Chromium (Debian's, never a downloaded one) driven by
  # playwright-core opens report.html built by `seatsim report` from SEATSIM_REPORT_TEST_INPUT
  # (a run folder: channels.csv, summary.json, model.json; copied, never written into).
  set(SEATSIM_REPORT_TEST_INPUT ${PROJECT_BINARY_DIR}/out/cami-sled
      CACHE PATH "Run folder whose report the browser test opens")
  set(SEATSIM_CHROMIUM /usr/bin/chromium CACHE FILEPATH "Chromium for the report browser test")
  option(SEATSIM_REPORT_TEST_WITH_SEATSIM
         "Browser test runs `seatsim report`; OFF: the same command behind a report-only main" ON)
  if(SEATSIM_REPORT_TEST_WITH_SEATSIM)
    set(report_cli $<TARGET_FILE:seatsim>)
  else()
    add_executable(seatsim_report_cli ${PROJECT_SOURCE_DIR}/tests/report/tool/report_cli.cpp
                                      ${PROJECT_SOURCE_DIR}/src/cli/report.cpp)
    target_link_libraries(seatsim_report_cli PRIVATE seatsim_report CLI11::CLI11)
    set(report_cli $<TARGET_FILE:seatsim_report_cli>)
  endif()
  set(png_args "")
  if(SEATSIM_REPORT_TEST_WITH_SEATSIM)
    set(png_args --pngs ${PROJECT_BINARY_DIR}/out/cami-sled/plots)  # written by report.RunCamiSled
  endif()
  add_test(NAME report.BrowserShowsRunData
           COMMAND ${SEATSIM_NODE} ${PROJECT_SOURCE_DIR}/tests/report/browser_test.mjs
                   --web ${web_dir} --cli ${report_cli} --input ${SEATSIM_REPORT_TEST_INPUT}
                   --partial ${PROJECT_SOURCE_DIR}/tests/report/fixtures/partial_run
                   --work ${CMAKE_CURRENT_BINARY_DIR}/browser_test --chromium ${SEATSIM_CHROMIUM} ${png_args})
  set_tests_properties(report.BrowserShowsRunData PROPERTIES TIMEOUT 300)
  if(SEATSIM_REPORT_TEST_WITH_SEATSIM)
    # The page under test is that of a real run of the default case (with its PNG plots),
    # checked against 14 CFR 25.562 by `seatsim check` so the page shows pass/fail.
    add_test(NAME report.RunCamiSled
             COMMAND $<TARGET_FILE:seatsim> run ${PROJECT_SOURCE_DIR}/cases/cami-sled.yaml
                     -o ${PROJECT_BINARY_DIR}/out/cami-sled --quiet --plots png)
    set_tests_properties(report.RunCamiSled PROPERTIES FIXTURES_SETUP cami_run TIMEOUT 300)
    add_test(NAME report.CheckCamiSled
             COMMAND $<TARGET_FILE:seatsim> check ${PROJECT_BINARY_DIR}/out/cami-sled --rule 14cfr25.562)
    set_tests_properties(report.CheckCamiSled PROPERTIES FIXTURES_REQUIRED cami_run FIXTURES_SETUP cami_checked)
    set_tests_properties(report.BrowserShowsRunData PROPERTIES FIXTURES_REQUIRED "cami_run;cami_checked")
  endif()
  # The sweep report (src/sweep, web/src/sweep.js) in the same browser, from a small real sweep.
  add_test(NAME sweep.BrowserShowsSweep
           COMMAND ${SEATSIM_NODE} ${PROJECT_SOURCE_DIR}/tests/sweep/browser_test.mjs
                   --web ${web_dir} --cli $<TARGET_FILE:seatsim>
                   --sweep ${PROJECT_SOURCE_DIR}/tests/sweep/data/short-grid.yaml
                   --work ${CMAKE_CURRENT_BINARY_DIR}/sweep_browser_test --chromium ${SEATSIM_CHROMIUM})
  set_tests_properties(sweep.BrowserShowsSweep PROPERTIES TIMEOUT 300)
endif()
