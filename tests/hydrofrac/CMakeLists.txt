# Tests of the hydraulic-fracturing workflow: fix stress/boundary (its traction law directly,
# label unit) and the quick case of examples/hydraulic_fracture (in.prepare -> in.hydrofrac).
bplbm_add_gtest(hydrofrac_stress_boundary_test SOURCES stress_boundary_test.cpp LABELS unit
                TIMEOUT 60)
target_include_directories(hydrofrac_stress_boundary_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)
