# Locate what the LAMMPS styles compile and link against.
#
# Headers: LAMMPS's own src/ tree (LAMMPS_SOURCE_DIR). Debian's liblammps-dev ships an incomplete
# header set (no atom_vec.h, utils.h without the bundled fmt), so we compile against the source
# package of the same version and link Debian's liblammps. If LAMMPS_SOURCE_DIR is not given,
# cmake/lammps-source.sh fetches that source package into a cache outside the clone.
#
# Library: find_package(LAMMPS) (Debian's liblammps-dev, or any LAMMPS install on
# CMAKE_PREFIX_PATH); or LAMMPS_LIBRARY pointing at liblammps.so of a build tree.
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS src/ directory (headers), same version as the library")
set(LAMMPS_LIBRARY "" CACHE FILEPATH "liblammps to link lmp_silo and the tests (default: find_package)")

if(NOT LAMMPS_SOURCE_DIR)
  execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/lammps-source.sh src
                  OUTPUT_VARIABLE _silo_lammps_tree OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _silo_rc)
  if(NOT _silo_rc EQUAL 0)
    message(FATAL_ERROR "Could not fetch the LAMMPS source package; pass -DLAMMPS_SOURCE_DIR=<lammps>/src")
  endif()
  set(LAMMPS_SOURCE_DIR "${_silo_lammps_tree}/src" CACHE PATH "LAMMPS src/ directory" FORCE)
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/atom_vec.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS src/ directory")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _silo_hdr_version REGEX "LAMMPS_VERSION")
# LAMMPS has no numeric version macro: LAMMPS_VERSION_NUMBER (YYYYMMDD) from "4 Feb 2025", for
# lammps-plugin/silo_compat.cpp.
if(NOT _silo_hdr_version MATCHES "\"([0-9]+) ([A-Z][a-z][a-z])[a-z]* ([0-9][0-9][0-9][0-9])\"")
  message(FATAL_ERROR "No release date in ${LAMMPS_SOURCE_DIR}/version.h: ${_silo_hdr_version}")
endif()
set(_silo_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _silo_months "${CMAKE_MATCH_2}" _silo_month)
if(_silo_month LESS 0)
  message(FATAL_ERROR "Unknown month in ${LAMMPS_SOURCE_DIR}/version.h: ${_silo_hdr_version}")
endif()
math(EXPR LAMMPS_VERSION_NUMBER "${CMAKE_MATCH_3} * 10000 + (${_silo_month} + 1) * 100 + ${CMAKE_MATCH_1}")
message(STATUS "LAMMPS headers: ${LAMMPS_SOURCE_DIR} (${_silo_hdr_version}, ${LAMMPS_VERSION_NUMBER})")

find_package(MPI REQUIRED COMPONENTS CXX)

if(LAMMPS_LIBRARY)
  add_library(LAMMPS::lammps UNKNOWN IMPORTED)
  set_target_properties(LAMMPS::lammps PROPERTIES IMPORTED_LOCATION "${LAMMPS_LIBRARY}"
                        INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
else()
  find_package(LAMMPS CONFIG REQUIRED)
endif()
message(STATUS "LAMMPS library: ${LAMMPS_LIBRARY}${LAMMPS_DIR}")

# silo_lammps_headers(target): compile against the source tree's headers, ahead of any other
# LAMMPS include directory (Debian's incomplete one comes with LAMMPS::lammps).
function(silo_lammps_headers target)
  target_include_directories(${target} SYSTEM BEFORE PRIVATE ${LAMMPS_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE LAMMPS_SMALLBIG
                             LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
  target_link_libraries(${target} PRIVATE MPI::MPI_CXX)
endfunction()
