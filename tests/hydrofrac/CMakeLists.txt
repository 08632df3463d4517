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
