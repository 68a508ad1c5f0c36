# silo_warnings(target): the project's warning set, applied to our own targets only (LAMMPS's
# headers come in as SYSTEM includes so their warnings are not ours to fix).
function(silo_warnings target)
  # -Wshadow=local is GCC's; clang (the fuzz build) has no such option
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                                           $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
endfunction()
