# Benchmarks (not tests). lbm_roofline: bandwidth probe + LBM kernel, JSON lines on stdout
# (and appended to $BPLBM_JSONL). Run: build/bench/lbm_roofline [--quick] [--threads N] [--probe-mib N]
add_executable(lbm_roofline lbm_roofline.cpp)
target_include_directories(lbm_roofline PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(lbm_roofline PRIVATE lbm bplbm_flags)
add_subdirectory(imb)

# Lid-driven cavity N^3 (D3Q19 BGK) in MLUPS, for comparisons with other LBM codes
# (BENCHMARKS.md): build/bench/cavity3d N STEPS [--threads T], or under mpirun.
if(BPLBM_WITH_MPI)
  add_executable(cavity3d cavity3d.cpp)
  target_include_directories(cavity3d PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_link_libraries(cavity3d PRIVATE lbm bplbm_flags)
endif()

# What a feature that is off costs (skip_features_<lattice>): build/bench/skip_features [--quick]
add_executable(skip_features skip_features.cpp)
target_include_directories(skip_features PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(skip_features PRIVATE lbm bplbm_flags)

# Studies (BENCHMARKS.md, "Run time against error" and "Stability envelope"): run through
# bench/accuracy_vs_time.sh and bench/stability.sh [--quick] [--out DIR], which also plot.
foreach(study accuracy_vs_time stability)
  add_executable(${study} ${study}.cpp)
  target_include_directories(${study} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_link_libraries(${study} PRIVATE lbm bplbm_flags)
endforeach()
# accuracy_vs_time's Sangani-Acrivos case is the set-up of tests/imb (imb_test_support.hpp).
target_include_directories(accuracy_vs_time PRIVATE ${PROJECT_SOURCE_DIR}/tests/imb)
