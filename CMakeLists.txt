cmake_minimum_required(VERSION 3.16)

# The version has one source: the EGG_VERSION_* lines of the public header
# (configure runs again when it changes).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/eggcontact.h" _egg_version_lines
     REGEX "^#define EGG_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS include/eggcontact.h)
foreach(_part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*EGG_VERSION_${_part} +([0-9]+).*" "\\1" EGG_VERSION_${_part} "${_egg_version_lines}")
endforeach()

project(eggcontact
        VERSION ${EGG_VERSION_MAJOR}.${EGG_VERSION_MINOR}.${EGG_VERSION_PATCH}
        DESCRIPTION "Contact detection between 2-D egg-shaped particles (geometric potential method)"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CheckLanguage)
find_package(GSL REQUIRED)

# The Fortran module (fortran/eggcontact.f90) goes into the same library
# when a Fortran compiler is there.
# OpenMP shares egg_batch_contacts' chunks among threads (without it the
# batch runs on the calling thread).
option(EGG_WITH_OPENMP "Threads in egg_batch_contacts (OpenMP)" ON)
if(EGG_WITH_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(NOT OpenMP_CXX_FOUND)
    set(EGG_WITH_OPENMP OFF)
  endif()
endif()

check_language(Fortran)
set(EGG_HAVE_FORTRAN OFF)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  set(EGG_HAVE_FORTRAN ON)
endif()
option(EGG_WITH_FORTRAN "Build the Fortran module eggcontact and its library eggcontact_fortran" ${EGG_HAVE_FORTRAN})
set(EGG_MODULE_DIR ${CMAKE_BINARY_DIR}/fortran)

set(EGG_SOURCES src/api.cpp src/batch.cpp src/broad_phase.cpp src/geometry.cpp src/gsl_solver.cpp src/metrics.cpp src/penetration.cpp src/point.cpp src/query.cpp)

# One set of objects, position independent, for both the shared and the static library.
add_library(eggcontact_objects OBJECT ${EGG_SOURCES})
set_target_properties(eggcontact_objects PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(eggcontact_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# -fno-exceptions: no exception can cross the C edge; -fno-math-errno: the
# library never reads errno, so sqrt compiles to one instruction;
# -ffp-contract=off: no fused multiply-add, so every CPU (and both clones of
# the hot path, src/query.hpp) gives the same bits.
# -Wno-psabi (GCC): the lock-step lanes (src/lanes.hpp) are 32-byte vectors
# passed between inlined functions inside the library; GCC's note that their
# ABI changed in GCC 4.6 concerns no interface of ours.
# -fno-tree-slp-vectorize (GCC): its SLP vectoriser can pair scalar
# products into a fused multiply-add (vfmaddsub) in the x86-64-v3 clone
# despite -ffp-contract=off; the lanes are explicit vectors and need it not
# (the instruction counts are the same or lower without it).
set(EGG_PRIVATE_FLAGS -fno-exceptions -fno-rtti -fno-math-errno -ffp-contract=off -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND EGG_PRIVATE_FLAGS -Wno-psabi -fno-tree-slp-vectorize)
endif()
target_compile_options(eggcontact_objects PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${EGG_PRIVATE_FLAGS}>
  # debug information changes no code; abidw/abidiff read the types from it
  -g)
target_link_libraries(eggcontact_objects PRIVATE GSL::gsl)
if(EGG_WITH_OPENMP)
  target_link_libraries(eggcontact_objects PRIVATE OpenMP::OpenMP_CXX)
endif()

add_library(eggcontact SHARED $<TARGET_OBJECTS:eggcontact_objects>)
set_target_properties(eggcontact PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} LINKER_LANGUAGE CXX)
target_include_directories(eggcontact PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eggcontact PRIVATE GSL::gsl m)
if(EGG_WITH_OPENMP)
  target_link_libraries(eggcontact PRIVATE OpenMP::OpenMP_CXX)
endif()
# only the egg_ functions are exported: hidden visibility in the sources,
# and nothing from static archives
target_link_options(eggcontact PRIVATE -Wl,--exclude-libs,ALL)

add_library(eggcontact_static STATIC $<TARGET_OBJECTS:eggcontact_objects>)
set_target_properties(eggcontact_static PROPERTIES OUTPUT_NAME eggcontact LINKER_LANGUAGE CXX)
target_include_directories(eggcontact_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eggcontact_static PUBLIC GSL::gsl m)
if(EGG_WITH_OPENMP)
  # the OpenMP runtime by its path, not the imported target: a consumer in C
  # (no CXX language) cannot look OpenMP's C++ flags up
  target_link_libraries(eggcontact_static PUBLIC ${OpenMP_CXX_LIBRARIES})
endif()

add_library(eggcontact::eggcontact ALIAS eggcontact)
add_library(eggcontact::eggcontact_static ALIAS eggcontact_static)

# The Fortran module in a library of its own (the convention of
# netCDF-Fortran and HDF5), so that the C library needs no Fortran runtime:
# Fortran codes link -leggcontact_fortran -leggcontact (or only -leggcontact:
# the installed libeggcontact.so is a linker script that adds the Fortran
# library to the programs that call the module).
if(EGG_WITH_FORTRAN)
  add_library(eggcontact_fortran_objects OBJECT fortran/eggcontact.f90)
  set_target_properties(eggcontact_fortran_objects PROPERTIES
    POSITION_INDEPENDENT_CODE ON Fortran_MODULE_DIRECTORY ${EGG_MODULE_DIR})
  add_library(eggcontact_fortran SHARED $<TARGET_OBJECTS:eggcontact_fortran_objects>)
  set_target_properties(eggcontact_fortran PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} LINKER_LANGUAGE Fortran)
  target_link_libraries(eggcontact_fortran PUBLIC eggcontact)
  target_include_directories(eggcontact_fortran PUBLIC $<BUILD_INTERFACE:${EGG_MODULE_DIR}>)
  add_library(eggcontact_fortran_static STATIC $<TARGET_OBJECTS:eggcontact_fortran_objects>)
  set_target_properties(eggcontact_fortran_static PROPERTIES OUTPUT_NAME eggcontact_fortran LINKER_LANGUAGE Fortran)
  target_link_libraries(eggcontact_fortran_static PUBLIC eggcontact_static)
  target_include_directories(eggcontact_fortran_static PUBLIC $<BUILD_INTERFACE:${EGG_MODULE_DIR}>)
  add_library(eggcontact::fortran ALIAS eggcontact_fortran)
  add_library(eggcontact::fortran_static ALIAS eggcontact_fortran_static)
endif()

# Install: libraries, header, module, CMake package, pkg-config file, all in
# the GNUInstallDirs places.  The CMake package and the pkg-config file come
# from the templates that plain make's install fills in the same way
# (cmake/*.in, eggcontact.pc.in), so that both installs give one tree.
if(EGG_WITH_FORTRAN)
  # libeggcontact.so, the name -leggcontact finds, is a linker script: the C
  # library, and the Fortran one only for a program that calls the module
  install(TARGETS eggcontact LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
  install(TARGETS eggcontact_fortran LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS eggcontact_fortran_static ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cmake/libeggcontact.so.in _script)
  string(REPLACE "@EGG_VERSION_MAJOR@" "${PROJECT_VERSION_MAJOR}" _script "${_script}")
  file(WRITE ${CMAKE_BINARY_DIR}/install/libeggcontact.so "${_script}")
  install(FILES ${CMAKE_BINARY_DIR}/install/libeggcontact.so DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  install(TARGETS eggcontact LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(TARGETS eggcontact_static ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/eggcontact.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(EGG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/eggcontact)
set(EGG_VERSION ${PROJECT_VERSION})
set(EGG_VERSION_MAJOR ${PROJECT_VERSION_MAJOR})
# How an installed file in folder FROM names the lib and include folders:
# through VAR, the prefix as the file finds it from its own place (UP, the
# way from FROM to the prefix), when the install folders are relative to the
# prefix; else by their absolute paths (UP is then empty).
function(egg_install_paths from var up lib inc)
  set(_up "")
  if(NOT IS_ABSOLUTE "${from}")
    file(RELATIVE_PATH _up "/root/${from}" "/root")
    string(REGEX REPLACE "/$" "" _up "${_up}")
  endif()
  foreach(_dir LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${_dir}}")
      set(_path_${_dir} "${CMAKE_INSTALL_${_dir}}")
    else()
      set(_path_${_dir} "\${${var}}/${CMAKE_INSTALL_${_dir}}")
    endif()
  endforeach()
  set(${up} "${_up}" PARENT_SCOPE)
  set(${lib} "${_path_LIBDIR}" PARENT_SCOPE)
  set(${inc} "${_path_INCLUDEDIR}" PARENT_SCOPE)
endfunction()
egg_install_paths("${EGG_CMAKE_DIR}" _egg_prefix EGG_CONFIG_UP EGG_CONFIG_LIBDIR EGG_CONFIG_INCLUDEDIR)
if(EGG_CONFIG_UP STREQUAL "")
  set(EGG_CONFIG_UP ".")
endif()
# the OpenMP runtime by name (gomp), as plain make links it
set(EGG_CONFIG_OPENMP "")
set(_omp_names "")
if(EGG_WITH_OPENMP)
  foreach(_lib ${OpenMP_CXX_LIB_NAMES})
    if(NOT _lib STREQUAL "pthread")  # (part of the C library since glibc 2.34)
      list(APPEND _omp_names ${_lib})
      string(APPEND EGG_CONFIG_OPENMP ";${_lib}")
    endif()
  endforeach()
endif()
configure_file(cmake/eggcontactConfig.cmake.in ${CMAKE_BINARY_DIR}/eggcontactConfig.cmake @ONLY)
configure_file(cmake/eggcontactConfigVersion.cmake.in ${CMAKE_BINARY_DIR}/eggcontactConfigVersion.cmake @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/eggcontactConfig.cmake ${CMAKE_BINARY_DIR}/eggcontactConfigVersion.cmake
        DESTINATION ${EGG_CMAKE_DIR})
# pkg-config: the same template as the Makefile's.  Relocatable: the prefix
# is found from the .pc file's own place (${pcfiledir}), so an install with
# `cmake --install --prefix P` anywhere works; an absolute libdir or
# includedir is written as it is, a relative one joined to the prefix.
egg_install_paths("${CMAKE_INSTALL_LIBDIR}/pkgconfig" prefix _up EGG_PC_LIBDIR EGG_PC_INCLUDEDIR)
if(_up STREQUAL "")
  set(EGG_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  set(EGG_PC_PREFIX "\${pcfiledir}/${_up}")
endif()
set(_omp_libs "")
foreach(_lib ${_omp_names})
  string(APPEND _omp_libs " -l${_lib}")
endforeach()
set(_pc_files eggcontact)
if(EGG_WITH_FORTRAN)
  list(APPEND _pc_files eggcontact-fortran)
endif()
foreach(_name ${_pc_files})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.pc.in _pc)
  string(REPLACE "@PREFIX@" "${EGG_PC_PREFIX}" _pc "${_pc}")
  string(REPLACE "@LIBDIR@" "${EGG_PC_LIBDIR}" _pc "${_pc}")
  string(REPLACE "@INCLUDEDIR@" "${EGG_PC_INCLUDEDIR}" _pc "${_pc}")
  string(REPLACE "@VERSION@" "${PROJECT_VERSION}" _pc "${_pc}")
  string(REPLACE "@OPENMP_LIBS@" "${_omp_libs}" _pc "${_pc}")
  file(WRITE ${CMAKE_BINARY_DIR}/${_name}.pc "${_pc}")
  install(FILES ${CMAKE_BINARY_DIR}/${_name}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
if(EGG_WITH_FORTRAN)
  # .mod files are compiler-specific: this one is for the compiler named here
  message(STATUS "eggcontact.mod for ${CMAKE_Fortran_COMPILER_ID} ${CMAKE_Fortran_COMPILER_VERSION}")
  install(FILES ${EGG_MODULE_DIR}/eggcontact.mod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
# the module's source, for another Fortran compiler than the one above
install(FILES fortran/eggcontact.f90 DESTINATION ${CMAKE_INSTALL_DATADIR}/eggcontact/fortran)

include(CTest)
add_subdirectory(examples)
add_subdirectory(bench)
# the LIGGGHTS host (liggghts/): built by default where LIGGGHTS is installed
option(EGG_WITH_LIGGGHTS "Build the LIGGGHTS host (liggghts-egg) when LIGGGHTS is installed" ON)
set(EGG_HOST_BUILT OFF)
if(EGG_WITH_LIGGGHTS)
  add_subdirectory(liggghts)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
