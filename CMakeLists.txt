cmake_minimum_required(VERSION 3.16)

# The version has one source: the EGG_VERSION_* lines of the public header.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/eggcontact.h" _egg_version_lines
     REGEX "^#define EGG_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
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
check_language(Fortran)
set(EGG_HAVE_FORTRAN OFF)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  set(EGG_HAVE_FORTRAN ON)
endif()
option(EGG_WITH_FORTRAN "Build the Fortran module eggcontact into the library" ${EGG_HAVE_FORTRAN})
set(EGG_MODULE_DIR ${CMAKE_BINARY_DIR}/fortran)

set(EGG_SOURCES src/api.cpp src/geometry.cpp src/gsl_solver.cpp src/query.cpp)
if(EGG_WITH_FORTRAN)
  list(APPEND EGG_SOURCES fortran/eggcontact.f90)
endif()

# One set of objects, position independent, for both the shared and the static library.
add_library(eggcontact_objects OBJECT ${EGG_SOURCES})
set_target_properties(eggcontact_objects PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  Fortran_MODULE_DIRECTORY ${EGG_MODULE_DIR})
target_include_directories(eggcontact_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# -fno-exceptions: no exception can cross the C edge; -fno-math-errno: the
# library never reads errno, so sqrt compiles to one instruction;
# -ffp-contract=off: no fused multiply-add, so every CPU (and both clones of
# the hot path, src/query.hpp) gives the same bits.
set(EGG_PRIVATE_FLAGS -fno-exceptions -fno-rtti -fno-math-errno -ffp-contract=off -Wall -Wextra)
target_compile_options(eggcontact_objects PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${EGG_PRIVATE_FLAGS}>)
target_link_libraries(eggcontact_objects PRIVATE GSL::gsl)

add_library(eggcontact SHARED $<TARGET_OBJECTS:eggcontact_objects>)
set_target_properties(eggcontact PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} LINKER_LANGUAGE CXX)
target_include_directories(eggcontact PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eggcontact PRIVATE GSL::gsl m)
if(EGG_WITH_FORTRAN)
  # the module's own procedures need the Fortran runtime; Fortran users
  # find eggcontact.mod beside the library's targets
  target_link_libraries(eggcontact PRIVATE ${CMAKE_Fortran_IMPLICIT_LINK_LIBRARIES})
  target_include_directories(eggcontact PUBLIC $<BUILD_INTERFACE:${EGG_MODULE_DIR}>)
endif()

add_library(eggcontact_static STATIC $<TARGET_OBJECTS:eggcontact_objects>)
set_target_properties(eggcontact_static PROPERTIES OUTPUT_NAME eggcontact LINKER_LANGUAGE CXX)
target_include_directories(eggcontact_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eggcontact_static PUBLIC GSL::gsl m)

add_library(eggcontact::eggcontact ALIAS eggcontact)

install(TARGETS eggcontact eggcontact_static
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/eggcontact.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(EGG_WITH_FORTRAN)
  # .mod files are compiler-specific: this one is for the compiler named here
  message(STATUS "eggcontact.mod for ${CMAKE_Fortran_COMPILER_ID} ${CMAKE_Fortran_COMPILER_VERSION}")
  install(FILES ${EGG_MODULE_DIR}/eggcontact.mod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()

include(CTest)
add_subdirectory(examples)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
