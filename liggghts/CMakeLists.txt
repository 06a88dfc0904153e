# The LIGGGHTS host: the egg styles, the driver liggghts-egg and the dump
# picture tool egg-svg.  Built when Debian's LIGGGHTS (liggghts,
# libliggghts-dev) and Open MPI are installed.
# An MPI wrapper without its headers (openmpi-bin without libopenmpi-dev:
# its mpicxx names a header folder that only the -dev package brings) makes
# FindMPI stop the whole configure, the C library's too; so the wrapper's
# header folders are looked at first, and the host is skipped if mpi.h is in
# none of them.
if(NOT MPI_CXX_COMPILER)
  find_program(MPI_CXX_COMPILER NAMES mpicxx mpic++ mpiCC)
endif()
if(MPI_CXX_COMPILER)
  execute_process(COMMAND ${MPI_CXX_COMPILER} -showme:incdirs OUTPUT_VARIABLE _egg_mpi_incdirs
                  RESULT_VARIABLE _egg_mpi_status ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_egg_mpi_status EQUAL 0 AND _egg_mpi_incdirs)  # (Open MPI's wrappers answer -showme)
    separate_arguments(_egg_mpi_incdirs UNIX_COMMAND "${_egg_mpi_incdirs}")
    set(_egg_mpi_header "")
    foreach(_dir ${_egg_mpi_incdirs})
      if(EXISTS "${_dir}/mpi.h")
        set(_egg_mpi_header "${_dir}/mpi.h")
      endif()
    endforeach()
    if(NOT _egg_mpi_header)
      string(REPLACE ";" " " _egg_mpi_incdirs "${_egg_mpi_incdirs}")
      message(STATUS "LIGGGHTS host: not built (${MPI_CXX_COMPILER} has no mpi.h in ${_egg_mpi_incdirs}: "
                     "apt-get install libopenmpi-dev)")
      set(EGG_HOST_BUILT OFF PARENT_SCOPE)
      return()
    endif()
  endif()
endif()
find_package(MPI COMPONENTS CXX QUIET)
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY liggghts)
if(NOT MPI_CXX_FOUND OR NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
  message(STATUS "LIGGGHTS host: not built (needs LIGGGHTS and Open MPI: "
                 "apt-get install liggghts libliggghts-dev openmpi-bin libopenmpi-dev)")
  set(EGG_HOST_BUILT OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "LIGGGHTS host: ${LIGGGHTS_LIBRARY}")
set(EGG_HOST_BUILT ON PARENT_SCOPE)

# the styles, shared by the driver and the host tests
add_library(egg_host STATIC register.cpp pair_egg.cpp fix_egg_history.cpp fix_nve_egg.cpp fix_wall_egg.cpp fix_insert_egg.cpp compute_egg.cpp)
set_target_properties(egg_host PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
# LIGGGHTS' headers as system headers: their own warnings are not ours
target_include_directories(egg_host SYSTEM PUBLIC ${LIGGGHTS_INCLUDE_DIR})
target_include_directories(egg_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OMPI_SKIP_MPICXX: LIGGGHTS needs only MPI's C interface
target_compile_definitions(egg_host PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_compile_options(egg_host PRIVATE -Wall -Wextra)
target_link_libraries(egg_host PUBLIC eggcontact ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)

add_executable(liggghts-egg driver.cpp)
target_link_libraries(liggghts-egg PRIVATE egg_host)
add_executable(egg-svg egg_svg.cpp)
set_target_properties(egg-svg PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(egg-svg PRIVATE -Wall -Wextra)
target_link_libraries(egg-svg PRIVATE eggcontact)
# installed, they find the library beside them (plain make's link it statically)
set_target_properties(liggghts-egg egg-svg PROPERTIES INSTALL_RPATH "\$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS liggghts-egg egg-svg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
