# Tests of the hydraulic-fracturing workflow: fix stress/boundary (its traction law and 3D bins
# directly, label unit), the quick case of examples/hydraulic_fracture (in.prepare ->
# in.hydrofrac) and the quick 3D sample of examples/hydraulic_fracture_3d (in.prepare3d, with the
# 3D stress boundary check in.stress3d here).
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

bplbm_add_gtest(hydrofrac3d_stress_test SOURCES hydrofrac3d_stress_test.cpp LABELS validation example
                TIMEOUT 300)
target_compile_definitions(hydrofrac3d_stress_test PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/hydrofrac3d_stress_test.d"
  HYDROFRAC3D_EXAMPLE="${PROJECT_SOURCE_DIR}/examples/hydraulic_fracture_3d"
  HYDROFRAC_TESTS="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(hydrofrac3d_stress_test bplbm)
target_link_libraries(hydrofrac3d_stress_test PRIVATE VTK::CommonDataModel VTK::IOXML)

# Bad input of fix stress/boundary: a clear ERROR naming the value, on 1 and 2 ranks.
set(HYDROFRAC_BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
foreach(np 1 2)
  foreach(case_message
          "empty_group|group nothing has 0 grains"
          "off_centre|boundary grains (non-empty sectors of 8"
          "no_stress|give the stress"
          "few_sectors|sectors N = 2 must be an integer >= 3"
          "target_unreachable|target PHI = 0.95 cannot be reached"
          "target_not_reached|compaction target not reached: area fraction 0.7"
          "cube_2d|cube is the 3D keyword; in 2D give sectors N"
          "empty_group_3d|group few has 2 grains; the boundary needs at least 4"
          "off_centre_3d|boundary grains (non-empty bins of the 96 of cube 4"
          "short_stress_3d|stress SXY needs a value"
          "skew_principal_3d|are not orthogonal (angle 45 degrees, not 90)"
          "zero_direction_3d|the direction of S2 is zero"
          "sectors_3d|sectors is the 2D keyword; in 3D give cube N"
          "thickness_3d|thickness is for 2D samples only"
          "cube_zero_3d|cube N = 0 must be an integer >= 1"
          "target_unreachable_3d|target PHI = 0.75 cannot be reached: no packing of spheres"
          "target_not_reached_3d|compaction target not reached: volume fraction 0.5")
    string(REPLACE "|" ";" parts "${case_message}")
    list(GET parts 0 case)
    list(GET parts 1 message)
    add_test(NAME hydrofrac_bad_${case}_np${np}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/liggghts/expect_error.sh --np ${np}
                     --mpiexec ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:bplbm>
                     ${HYDROFRAC_BAD}/in.${case} "${message}" -var base ${HYDROFRAC_BAD}/in.base
                     -var base3d ${HYDROFRAC_BAD}/in.base3d)
    set_tests_properties(hydrofrac_bad_${case}_np${np} PROPERTIES LABELS "unit;mpi" TIMEOUT 120
                         PROCESSORS ${np})
  endforeach()
endforeach()
