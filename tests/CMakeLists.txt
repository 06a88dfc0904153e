# CMocka: its CMake package changed across versions (a cmocka::cmocka target
# in newer ones, CMOCKA_LIBRARIES / CMOCKA_INCLUDE_DIR in 1.1.5, Debian 12's),
# and some installs have only the pkg-config file.
find_package(cmocka CONFIG QUIET)
if(TARGET cmocka::cmocka)
  set(EGG_CMOCKA cmocka::cmocka)
elseif(CMOCKA_LIBRARIES)
  add_library(egg_cmocka INTERFACE)
  target_include_directories(egg_cmocka INTERFACE ${CMOCKA_INCLUDE_DIR})
  target_link_libraries(egg_cmocka INTERFACE ${CMOCKA_LIBRARIES})
  set(EGG_CMOCKA egg_cmocka)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
  set(EGG_CMOCKA PkgConfig::CMOCKA)
endif()

add_library(egg_reference STATIC reference.c metrics_reference.c)
target_link_libraries(egg_reference PUBLIC m)

find_package(Threads REQUIRED)

function(egg_cmocka_test name)
  add_executable(${name} ${name}.c)
  set_target_properties(${name} PROPERTIES C_STANDARD 99)
  target_link_libraries(${name} PRIVATE eggcontact egg_reference ${EGG_CMOCKA} m ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

egg_cmocka_test(test_shapes)
egg_cmocka_test(test_contact)
egg_cmocka_test(test_wall)
egg_cmocka_test(test_solvers GSL::gsl Threads::Threads)
egg_cmocka_test(test_properties)
egg_cmocka_test(test_batch)
egg_cmocka_test(test_penetration)
egg_cmocka_test(test_deep)

# Claims inside the library (C++: it includes src/'s headers).
add_executable(test_internals test_internals.cpp)
set_target_properties(test_internals PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(test_internals PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_internals PRIVATE eggcontact egg_reference ${EGG_CMOCKA} m)
add_test(NAME test_internals COMMAND test_internals)

# The public header is plain C89 and also C++.
add_library(test_header_c89 OBJECT header_c89.c)
set_target_properties(test_header_c89 PROPERTIES C_STANDARD 90 C_EXTENSIONS OFF)
target_compile_options(test_header_c89 PRIVATE -std=c89 -pedantic -Wall -Wextra -Werror)
target_include_directories(test_header_c89 PRIVATE ${PROJECT_SOURCE_DIR}/include)
add_library(test_header_cxx OBJECT header_cxx.cpp)
target_compile_options(test_header_cxx PRIVATE -pedantic -Wall -Wextra -Werror)
target_include_directories(test_header_cxx PRIVATE ${PROJECT_SOURCE_DIR}/include)
# Registered as tests so that a header that stops compiling fails `ctest`
# (not only the build): each test recompiles its file from scratch.
add_test(NAME header_c89
         COMMAND ${CMAKE_C_COMPILER} -std=c89 -pedantic -Wall -Wextra -Werror
                 -I${PROJECT_SOURCE_DIR}/include -fsyntax-only ${CMAKE_CURRENT_SOURCE_DIR}/header_c89.c)
add_test(NAME header_cxx
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++98 -pedantic -Wall -Wextra -Werror
                 -I${PROJECT_SOURCE_DIR}/include -fsyntax-only ${CMAKE_CURRENT_SOURCE_DIR}/header_cxx.cpp)

# The two clones of the hot path (AVX2 and baseline, src/query.hpp) give the
# same bits: the same contacts from a library built without the clones.
list(FILTER EGG_SOURCES INCLUDE REGEX "\\.cpp$")
list(TRANSFORM EGG_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
add_library(eggcontact_baseline STATIC ${EGG_SOURCES})
set_target_properties(eggcontact_baseline PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(eggcontact_baseline PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(eggcontact_baseline PRIVATE EGG_NO_CLONES)
target_compile_options(eggcontact_baseline PRIVATE ${EGG_PRIVATE_FLAGS})
target_link_libraries(eggcontact_baseline PUBLIC GSL::gsl m)
add_executable(dump_contacts dump_contacts.c)
target_link_libraries(dump_contacts PRIVATE eggcontact_static m)
add_executable(dump_contacts_baseline dump_contacts.c)
set_target_properties(dump_contacts_baseline PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(dump_contacts_baseline PRIVATE eggcontact_baseline m)
add_test(NAME clones_same_bits
         COMMAND sh -c "$<TARGET_FILE:dump_contacts> > clones_a.txt && $<TARGET_FILE:dump_contacts_baseline> > clones_b.txt && cmp clones_a.txt clones_b.txt")
# ... and, more directly, no fused multiply-add in the library, which GCC's
# vectorizer can emit despite -ffp-contract=off (the script says how).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME no_fused_multiply_add COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumers/no_fma.sh
                                              $<TARGET_FILE:eggcontact> ${CMAKE_OBJDUMP})
  set_tests_properties(no_fused_multiply_add PROPERTIES SKIP_RETURN_CODE 77)
endif()

if(EGG_WITH_FORTRAN)
  add_executable(test_fortran_layout fortran/test_fortran_layout.f90 fortran/layout_c.c)
  target_link_libraries(test_fortran_layout PRIVATE eggcontact_fortran)
  add_test(NAME test_fortran_layout COMMAND test_fortran_layout)
  add_executable(test_fortran fortran/test_fortran.f90 fortran/layout_c.c)
  target_link_libraries(test_fortran PRIVATE eggcontact_fortran)
  add_test(NAME test_fortran COMMAND test_fortran)
endif()

# Packaging: consumers of the installed tree, exported symbols, ABI.
add_test(NAME consumers COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumers/install.sh ${CMAKE_BINARY_DIR}
                                   ${PROJECT_SOURCE_DIR})
add_test(NAME consumers_partial_mpi COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumers/partial_mpi.sh ${PROJECT_SOURCE_DIR}
                                           ${CMAKE_CURRENT_BINARY_DIR}/partial_mpi)
add_test(NAME exported_symbols COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumers/symbols.sh
                                          $<TARGET_FILE:eggcontact> $<$<BOOL:${EGG_WITH_FORTRAN}>:$<TARGET_FILE:eggcontact_fortran>>)
add_test(NAME abi_baseline COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumers/abi.sh $<TARGET_FILE:eggcontact>
                                      ${PROJECT_SOURCE_DIR})
set_tests_properties(abi_baseline PROPERTIES SKIP_RETURN_CODE 77)

# The LIGGGHTS host (liggghts/): its tests where it is built, else each
# reports skipped with the reason.
set(EGG_HOST_TESTS host_circles_match_gran host_ranks_agree host_matches_library host_gaps host_bad_input host_energy host_crowd host_polydisperse host_restart_1 host_restart_2 host_lab_insert host_lab_contacts host_lab_walls host_study_quick)
if(EGG_HOST_BUILT)
  add_subdirectory(host)
else()
  foreach(_t ${EGG_HOST_TESTS})
    add_test(NAME ${_t} COMMAND sh -c "echo 'skipped: the LIGGGHTS host is not built (apt-get install liggghts libliggghts-dev openmpi-bin libopenmpi-dev)'; exit 77")
    set_tests_properties(${_t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
