# Tests of the LIGGGHTS host.  Open MPI refuses root unless told; the two
# variables tell it (and mean nothing to other users).
set(_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_executable(host_check host_check.cpp)
set_target_properties(host_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(host_check PRIVATE -Wall -Wextra)
target_link_libraries(host_check PRIVATE egg_host)
add_executable(lab_check lab_check.cpp)
set_target_properties(lab_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(lab_check PRIVATE -Wall -Wextra)
target_link_libraries(lab_check PRIVATE egg_host)

add_test(NAME host_circles_match_gran
         COMMAND sh -c "$<TARGET_FILE:host_check> circles && $<TARGET_FILE:host_check> circles-run")
add_test(NAME host_ranks_agree
         COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:host_check> ranks)
add_test(NAME host_matches_library COMMAND host_check library)
add_test(NAME host_gaps
         COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:host_check> gaps)
add_test(NAME host_crowd
         COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:host_check> crowd)
add_test(NAME host_bad_input
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:liggghts-egg> ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
# a size ratio of 10 settles on 2 ranks, eggs holding more than 16 springs
add_test(NAME host_polydisperse
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/polydisperse.sh $<TARGET_FILE:liggghts-egg> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/polydisperse)
# the experiment tools: insertion, the contacts' output, walls that move and hold a stress
foreach(_what insert contacts walls)
  add_test(NAME host_lab_${_what}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:lab_check> ${_what})
endforeach()
# a run split by write_restart / read_restart equals the whole run to the bit
foreach(_ranks 1 2)
  add_test(NAME host_restart_${_ranks}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh $<TARGET_FILE:liggghts-egg> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/restart_${_ranks} ${_ranks})
endforeach()
# the study across K, quick: every run, the table and the charts
add_test(NAME host_study_quick
         COMMAND sh -c "${PROJECT_SOURCE_DIR}/scripts/study --quick --build ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/study && for f in study.md stress_ratio.svg volumetric.svg rose.svg chains.svg; do test -s ${CMAKE_CURRENT_BINARY_DIR}/study/$f || { echo missing $f; exit 1; }; done")
# an elastic gas keeps its energy with the default contact
add_test(NAME host_energy
         COMMAND sh ${PROJECT_SOURCE_DIR}/bench/gas-energy $<TARGET_FILE:liggghts-egg> ${CMAKE_CURRENT_BINARY_DIR}/energy test)
set_tests_properties(${EGG_HOST_TESTS} PROPERTIES ENVIRONMENT "${_mpi_env}" TIMEOUT 300)
