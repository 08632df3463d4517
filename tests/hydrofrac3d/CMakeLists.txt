# The quick case of examples/hydraulic_fracture_3d: the stand-in sample (in.stand_in_sample, the
# interface of in.prepare3d) and in.hydrofrac3d on 1 and 2 ranks: mass balance, breakdown, ranks.
bplbm_add_gtest(hydrofrac3d_quick_test SOURCES hydrofrac3d_test.cpp LABELS validation example mpi
                TIMEOUT 300)
set_tests_properties(hydrofrac3d_quick_test PROPERTIES PROCESSORS 2)
target_compile_definitions(hydrofrac3d_quick_test PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/hydrofrac3d_quick_test.d"
  HYDROFRAC3D_EXAMPLE="${PROJECT_SOURCE_DIR}/examples/hydraulic_fracture_3d"
  HYDROFRAC3D_TESTS="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(hydrofrac3d_quick_test bplbm)

# Bad input of in.hydrofrac3d: a sample without a cavity stops with an ERROR naming it.
foreach(np 1 2)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/bad_no_cavity_np${np})  # it writes a sample and post/
  file(MAKE_DIRECTORY ${dir})
  add_test(NAME hydrofrac3d_bad_no_cavity_np${np} WORKING_DIRECTORY ${dir}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/liggghts/expect_error.sh --np ${np}
                   --mpiexec ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:bplbm>
                   ${CMAKE_CURRENT_SOURCE_DIR}/bad/in.no_cavity "no cavity at the origin"
                   -var tests ${CMAKE_CURRENT_SOURCE_DIR}
                   -var example ${PROJECT_SOURCE_DIR}/examples/hydraulic_fracture_3d)
  set_tests_properties(hydrofrac3d_bad_no_cavity_np${np} PROPERTIES LABELS "unit;mpi" TIMEOUT 120
                       PROCESSORS ${np})
endforeach()
