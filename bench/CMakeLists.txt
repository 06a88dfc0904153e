add_executable(egg_bench bench.c ${PROJECT_SOURCE_DIR}/tests/reference.c)
target_include_directories(egg_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(egg_bench PRIVATE eggcontact_static m)
if(BUILD_TESTING)
  # a smoke run, so that the benchmark cannot rot (no timing is checked)
  add_test(NAME bench_quick COMMAND egg_bench --quick)
endif()

# The verdict sweep (docs/validity.md): every Newton verdict against the depth.
add_executable(egg_verdicts verdicts.c)
target_include_directories(egg_verdicts PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(egg_verdicts PRIVATE eggcontact_static m)
if(BUILD_TESTING)
  # 4e5 pairs (about 12 s), every verdict against the depth: the test that
  # catches a separating line (src/query.cpp, separated_at) proving a miss
  # where the eggs touch.  Mutated to take egg 2's support point from its
  # start, unconverged, the sweep finds 4 disagreements; the unit tests none.
  add_test(NAME verdict_sweep COMMAND egg_verdicts 400000 12)
endif()

# Two builds of the library on the same random pairs (bench/ab.c): verdicts,
# statuses, and overlaps or depths against the reference where they differ.
add_executable(egg_ab ab.c)
target_include_directories(egg_ab PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(egg_ab PRIVATE eggcontact_static egg_reference m ${CMAKE_DL_LIBS})  # (the static library places the pairs)

# Mixed high-K pairs against the reference (--check) and for instruction counts.
add_executable(egg_mixed_high_k mixed_high_k.c)
target_include_directories(egg_mixed_high_k PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(egg_mixed_high_k PRIVATE eggcontact_static egg_reference m)

# A DEM-realistic scene from a LIGGGHTS dump (make study's samples): the
# batch's cost at about 1% overlaps (bench/count-instructions --dump).
add_executable(egg_dump_scene dump_scene.c)
target_link_libraries(egg_dump_scene PRIVATE eggcontact_static m)

# Binary collisions with the host's force law (liggghts/force_law.hpp, which
# needs no LIGGGHTS): energy after / before, GP against the depth.
# (collide.cpp: one collision, for this tool and the energy column of egg_tradeoff)
add_library(egg_collide STATIC collide.cpp)
set_target_properties(egg_collide PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(egg_collide PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/liggghts)
target_compile_options(egg_collide PRIVATE -Wall -Wextra)
target_link_libraries(egg_collide PUBLIC eggcontact_static m)
add_executable(egg_collisions collisions.cpp)
set_target_properties(egg_collisions PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(egg_collisions PRIVATE ${PROJECT_SOURCE_DIR}/liggghts ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(egg_collisions PRIVATE -Wall -Wextra)
target_link_libraries(egg_collisions PRIVATE egg_collide)
if(BUILD_TESTING)
  # the default contact keeps the energy of elastic collisions
  add_test(NAME binary_collisions COMMAND egg_collisions --check)
endif()

# The speed-accuracy trade against the alternatives (issue: the benchmark):
# libccd (Debian libccd-dev) for the MPR and GJK+EPA comparators when found.
find_package(ccd QUIET)
add_executable(egg_tradeoff tradeoff.c ${PROJECT_SOURCE_DIR}/tests/reference.c)
target_include_directories(egg_tradeoff PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(egg_tradeoff PRIVATE egg_collide eggcontact_static m)
# (the flags, for the report)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bench_flags.h
     "#define EGG_BENCH_FLAGS \"${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}, C flags '${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_bt}}'; library: ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} -std=c++17 '${CMAKE_CXX_FLAGS_${_bt}}' -fno-math-errno -ffp-contract=off, hot path cloned for x86-64-v3 and baseline\"\n")
target_include_directories(egg_tradeoff PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
if(ccd_FOUND)
  target_compile_definitions(egg_tradeoff PRIVATE EGG_HAVE_CCD)
  target_link_libraries(egg_tradeoff PRIVATE ccd)
endif()
if(BUILD_TESTING)
  add_test(NAME tradeoff_quick COMMAND egg_tradeoff --quick --csv tradeoff_quick.csv --svg tradeoff_quick.svg)
endif()


# Accuracy of a shape space against the long-double reference (egg_accuracy):
# a change of the searches measured beside its instruction counts.
add_executable(egg_accuracy accuracy.c)
target_include_directories(egg_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(egg_accuracy PRIVATE eggcontact_static egg_reference m)
