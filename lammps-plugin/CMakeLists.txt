# The LAMMPS styles, built two ways from the same objects:
#   siloplugin.so  for `plugin load` into a LAMMPS with the PLUGIN package
#   lmp_silo       LAMMPS with the styles registered at start (Debian's LAMMPS has no PLUGIN)
#   Both link the core library (shapes, contact formulas) and LAMMPS/MPI only: not the analysis.

add_library(silo_styles OBJECT fix_obstacle.cpp obstacle_parts.cpp fix_outflow.cpp
                               fix_freeze_silo.cpp fix_stability.cpp silo_compat.cpp
                               compute_obstacle_profile.cpp compute_silo_exit.cpp
                               pair_gran_hertz_history_2d.cpp fix_nve_sphere_2d.cpp
                               fix_wall_gran_2d.cpp fix_gravity_2d.cpp contact_time.cpp
                               siloplugin.cpp)
target_include_directories(silo_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
silo_lammps_headers(silo_styles)
# the 2d pair style derives from the GRANULAR package's gran/hertz/history; its and the 2d wall's
# square roots are of non-negative numbers, so no errno check (the results are the same)
target_include_directories(silo_styles SYSTEM PUBLIC ${LAMMPS_SOURCE_DIR}/GRANULAR)
set_source_files_properties(pair_gran_hertz_history_2d.cpp fix_wall_gran_2d.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(silo_styles PUBLIC silo_core)
silo_warnings(silo_styles)

# Symbols of LAMMPS are resolved from the executable that loads the plugin: no liblammps here,
# so one .so serves any LAMMPS of this version and configuration.
add_library(siloplugin MODULE $<TARGET_OBJECTS:silo_styles>)
set_target_properties(siloplugin PROPERTIES PREFIX "" SUFFIX ".so")
target_link_libraries(siloplugin PRIVATE silo_core MPI::MPI_CXX)

add_executable(lmp_silo lmp_silo.cpp $<TARGET_OBJECTS:silo_styles>)
silo_lammps_headers(lmp_silo)
target_link_libraries(lmp_silo PRIVATE silo_core LAMMPS::lammps)
silo_warnings(lmp_silo)

install(TARGETS lmp_silo RUNTIME DESTINATION bin)
install(TARGETS siloplugin LIBRARY DESTINATION lib/silocsd)
