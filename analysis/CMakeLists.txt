# The analysis library (csd) and its command-line front end (csd_cli, installed as `csd`).
find_package(GSL REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

# The scene's definition files (inputs/shapes.tsv, thresholds.tsv, series.tsv) built into the
# library as the constant `symbol`: csd needs no file at run time, and editing a file
# reconfigures and rebuilds.
function(silo_builtin_tsv name symbol)
  set(file ${PROJECT_SOURCE_DIR}/inputs/${name}.tsv)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} SILO_TSV_TEXT)
  if(SILO_TSV_TEXT MATCHES "[)]silo_tsv")
    message(FATAL_ERROR "${file} holds ')silo_tsv', the end of the string csd embeds it in.")
  endif()
  set(SILO_TSV_NAME ${name})
  set(SILO_TSV_SYMBOL ${symbol})
  configure_file(src/builtin_tsv.cpp.in ${name}_data.cpp @ONLY)
endfunction()
silo_builtin_tsv(shapes kBuiltinShapesTsv)
silo_builtin_tsv(thresholds kBuiltinThresholdsTsv)
silo_builtin_tsv(series kBuiltinSeriesTsv)
# The silo's width: in.silo's paper_box_w (the paper's scenes), read from the input itself.
set(SILO_IN_SILO ${PROJECT_SOURCE_DIR}/inputs/in.silo)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SILO_IN_SILO})
file(STRINGS ${SILO_IN_SILO} SILO_BOX_W_LINE REGEX "^variable +paper_box_w +equal +[0-9.]+")
string(REGEX REPLACE "^variable +paper_box_w +equal +([0-9.]+).*" "\\1" SILO_BOX_W
                     "${SILO_BOX_W_LINE}")
if(NOT SILO_BOX_W MATCHES "^[0-9]+([.][0-9]+)?$")
  message(FATAL_ERROR "inputs/in.silo has no line 'variable paper_box_w equal <width>' (found: "
                      "'${SILO_BOX_W_LINE}'); csd takes the silo's width from it.")
endif()

add_library(csd STATIC
  src/errors.cpp
  src/lines.cpp
  src/avetime.cpp
  src/dump.cpp
  src/log.cpp
  src/series.cpp
  src/stream.cpp
  src/fit.cpp
  src/hinge.cpp
  src/window.cpp
  src/run.cpp
  src/shapes.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shapes_data.cpp
  src/thresholds.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/thresholds_data.cpp
  src/columns.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/series_data.cpp
  src/tsv.cpp
  src/csdfit.cpp
  src/table.cpp
  src/plot.cpp
  src/convergence.cpp
  src/profile.cpp
  src/beverloo.cpp
  src/avalanche.cpp
  src/avalanche_table.cpp
  src/packing.cpp
  src/replicas.cpp
  src/beyond.cpp
  src/budget.cpp
  src/csdmodel.cpp
  src/report.cpp
  src/causes.cpp
  src/report_tables.cpp
  src/collect.cpp
  src/stability_study.cpp)
target_compile_definitions(csd PUBLIC SILO_BOX_W=${SILO_BOX_W})
target_include_directories(csd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csd PUBLIC silo_core GSL::gsl ZLIB::ZLIB nlohmann_json::nlohmann_json
                          PRIVATE Eigen3::Eigen fmt::fmt)
silo_warnings(csd)

add_executable(csd_cli
  cli/main.cpp
  cli/options.cpp
  cli/input.cpp
  cli/run.cpp
  cli/fit.cpp
  cli/table.cpp
  cli/plot.cpp
  cli/beverloo.cpp
  cli/convergence.cpp
  cli/stability.cpp
  cli/stability_study.cpp
  cli/profile.cpp
  cli/exit.cpp
  cli/avalanches.cpp
  cli/packing.cpp
  cli/replicas.cpp
  cli/beyond.cpp
  cli/shapes.cpp
  cli/report.cpp
  cli/report_avalanches.cpp
  cli/report_beyond.cpp
  cli/report_stability.cpp
  cli/report_performance.cpp
  cli/causes.cpp
  cli/report_reproduction.cpp
  cli/collect.cpp)
set_target_properties(csd_cli PROPERTIES OUTPUT_NAME csd)
target_link_libraries(csd_cli PRIVATE csd CLI11::CLI11 fmt::fmt)
silo_warnings(csd_cli)
