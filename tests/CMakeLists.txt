# Test suite. Labels: unit, mpi, validation, example.
# `ctest -L unit` runs the fast unit tests; the default `ctest` runs everything.

set(BPLBM_TEST_COMMON ${CMAKE_CURRENT_SOURCE_DIR}/common)
set(BPLBM_MPIEXEC ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)

# bplbm_add_gtest(NAME SOURCES src... [LABELS l...] [LIBS lib...] [TIMEOUT s])
# One GoogleTest executable registered as one CTest test.
function(bplbm_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${BPLBM_TEST_COMMON})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main bplbm_flags ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                                          ENVIRONMENT "BPLBM_TEST=${name}")
endfunction()

# bplbm_add_rank_test(NAME COMMAND cmd... OUTPUT file [RANKS 1 2 4] [RTOL r] [LABELS l...])
# Runs `cmd` under mpirun on each rank count, each in its own directory, and compares the
# numbers in OUTPUT (relative tolerance RTOL, 0 = identical text) between rank counts.
function(bplbm_add_rank_test name)
  cmake_parse_arguments(T "" "OUTPUT;RTOL;TIMEOUT" "COMMAND;RANKS;LABELS" ${ARGN})
  if(NOT T_RANKS)
    set(T_RANKS 1 2 4)
  endif()
  if(NOT T_RTOL)
    set(T_RTOL 0)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  string(REPLACE ";" " " ranks "${T_RANKS}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/tools/compare_ranks.sh
                   --mpiexec "${MPIEXEC_EXECUTABLE}" --ranks "${ranks}" --output ${T_OUTPUT}
                   --rtol ${T_RTOL} --compare $<TARGET_FILE:compare_numbers>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/${name} -- ${T_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS "mpi;${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                                          PROCESSORS 2)
endfunction()

add_executable(compare_numbers tools/compare_numbers.cpp)
target_link_libraries(compare_numbers PRIVATE bplbm_flags)

# Each component owns a subdirectory with its own CMakeLists.txt. Those that run the bplbm
# executable (LIGGGHTS styles) are left out of a build without LIGGGHTS.
set(BPLBM_LIGGGHTS_TEST_SUBDIRS bpm fix fuzz hydrofrac hydrofrac3d liggghts)
file(GLOB BPLBM_TEST_SUBDIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file ${BPLBM_TEST_SUBDIRS})
  get_filename_component(sub ${list_file} DIRECTORY)
  get_filename_component(sub_name ${sub} NAME)
  if(NOT BPLBM_WITH_LIGGGHTS AND sub_name IN_LIST BPLBM_LIGGGHTS_TEST_SUBDIRS)
    continue()
  endif()
  add_subdirectory(${sub})
endforeach()
