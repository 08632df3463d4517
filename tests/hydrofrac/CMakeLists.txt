# Tests of the hydraulic-fracturing workflow: fix stress/boundary (its traction law directly,
# label unit) and the quick case of examples/hydraulic_fracture (in.prepare -> in.hydrofrac).
bplbm_add_gtest(hydrofrac_stress_boundary_test SOURCES stress_boundary_test.cpp LABELS unit
                TIMEOUT 60)
target_include_directories(hydrofrac_stress_boundary_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)

if(NOT TARGET bplbm)  # configured with -DBPLBM_WITH_LIGGGHTS=OFF
  return()
endif()

bplbm_add_gtest(hydrofrac_quick_test SOURCES hydrofrac_test.cpp LABELS validation example
                TIMEOUT 600)
target_compile_definitions(hydrofrac_quick_test PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/hydrofrac_quick_test.d"
  HYDROFRAC_EXAMPLE="${PROJECT_SOURCE_DIR}/examples/hydraulic_fracture")
add_dependencies(hydrofrac_quick_test bplbm)
target_link_libraries(hydrofrac_quick_test PRIVATE VTK::CommonDataModel VTK::IOXML)

# Bad input of fix stress/boundary: a clear ERROR naming the value, on 1 and 2 ranks.
set(HYDROFRAC_BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
foreach(np 1 2)
  foreach(case_message
          "empty_group|group nothing has 0 grains"
          "off_centre|boundary grains (non-empty sectors of 8"
          "no_stress|give the stress"
          "few_sectors|sectors N = 2 must be an integer >= 3"
          "three_d|works in 2D only"
          "target_unreachable|target PHI = 0.95 cannot be reached"
          "target_not_reached|compaction target not reached: area fraction 0.7")
    string(REPLACE "|" ";" parts "${case_message}")
    list(GET parts 0 case)
    list(GET parts 1 message)
    add_test(NAME hydrofrac_bad_${case}_np${np}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/liggghts/expect_error.sh --np ${np}
                     --mpiexec ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:bplbm>
                     ${HYDROFRAC_BAD}/in.${case} "${message}" -var base ${HYDROFRAC_BAD}/in.base)
    set_tests_properties(hydrofrac_bad_${case}_np${np} PROPERTIES LABELS "unit;mpi" TIMEOUT 120
                         PROCESSORS ${np})
  endforeach()
endforeach()
