# The core library: what the LAMMPS styles and the analysis library share, without either's
# dependencies. Contact formulas of the time-step check (GSL only) and the obstacle shapes and
# outlines (pure geometry); unit-tested on its own.
find_package(GSL REQUIRED)

add_library(silo_core STATIC src/contact.cpp src/errors.cpp src/gsl_guard.cpp src/shapes.cpp)
target_include_directories(silo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(silo_core PUBLIC GSL::gsl)
silo_warnings(silo_core)
