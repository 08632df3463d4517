# fix lb/imb: validation cases of examples/validation run through bplbm, and bad input.
set(FIX_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/validation)

bplbm_add_gtest(fix_lb_imb_validation SOURCES fix_validation_test.cpp LABELS validation
                TIMEOUT 900)
target_compile_definitions(fix_lb_imb_validation PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_EXAMPLES="${FIX_EXAMPLES}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  BPLBM_TESTS="${CMAKE_CURRENT_SOURCE_DIR}")

# Drafting-kissing-tumbling of two discs: the phases in order, and the kissing time and peak
# settling speed at 10 vs 20 cells per diameter (two runs, ~25 s of CPU).
bplbm_add_gtest(fix_lb_imb_dkt SOURCES dkt_test.cpp LABELS validation TIMEOUT 900)
target_compile_definitions(fix_lb_imb_dkt PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_EXAMPLES="${FIX_EXAMPLES}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}")

# fix_lb_imb_KIND_NAME_np1 and _np2: tests/liggghts/expect_KIND.sh (KIND error or warning) runs
# SCRIPT with -var dir DIR and the further arguments on 1 and 2 ranks and looks for MESSAGE.
function(add_expect_test kind name script message dir)
  foreach(np 1 2)
    add_test(NAME fix_lb_imb_${kind}_${name}_np${np}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/liggghts/expect_${kind}.sh --np ${np}
                     --mpiexec ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:bplbm> ${script} "${message}"
                     -var dir ${dir} ${ARGN})
    set_tests_properties(fix_lb_imb_${kind}_${name}_np${np} PROPERTIES LABELS unit TIMEOUT 150
                         PROCESSORS ${np})
  endforeach()
endfunction()

# Every bad input gives a clear ERROR naming the value, on 1 and 2 ranks (no crash, no hang).
set(bad_cases
  "tau_too_small|tau = 0.5 must be > 0.5"
  "unknown_keyword|unknown keyword 'colission'"
  "missing_dx|dx, nu and rho are required (missing: dx)"
  "tau_and_dt|give exactly one of tau and dt_lb"
  "box_not_whole_cells|box length 0.004 along x is not a whole number of cells of dx = 0.0003"
  "dt_not_multiple|is not a whole multiple of the DEM timestep"
  "substeps_mismatch|substeps 2 * DEM timestep 0.001 != LB time step 0.001"
  "bad_collision|collision = mrt is not one of bgk, trt"
  "periodic_mismatch|bc ylo periodic does not match the box"
  "missing_region|source region hole does not exist"
  "radius_scale_range|radius_scale = 1.5 must be in"
  "grain_too_small|is 1.5 cells"
  "mach_too_high|Mach number 0.866 exceeds 0.3"
  "nan_velocity|instability at step 1"
  "region_deleted|source region hole no longer exists"
  "change_box|the box changed along x since the lattice was made"
  "shrink_wrap|needs a box of fixed size"
  "grain_larger_than_box|exceeds the box length 0.002 along y"
  "vtk_not_a_directory|cannot use VTK output directory 'notadir': not a directory"
  "checkpoint_unwritable|checkpoint failed: cannot create"
  "coincident_grains|are 0 apart, at the same position"
  "grain_through_wall|is outside the lattice [0, 0.002] by more than half a cell"
  "source_pressure_too_high|pressure 2 = 0.6 rho c_s^2 (rho c_s^2 = 3.333 = rho dx^2 / (3 dt_lb^2)) reaches the guard's density limit 0.5"
  "source_rate_mach|rate 0.0001 adds 10 lattice mass per LB step to 64 cells"
  "restart_other_extent|lower corner is at (0, 0, -5e-05)")
foreach(entry ${bad_cases})
  string(FIND "${entry}" "|" bar)
  string(SUBSTRING "${entry}" 0 ${bar} case)
  math(EXPR start "${bar} + 1")
  string(SUBSTRING "${entry}" ${start} -1 message)
  add_expect_test(error ${case} ${CMAKE_CURRENT_SOURCE_DIR}/bad/${case}.in "${message}"
                  ${CMAKE_CURRENT_SOURCE_DIR}/bad)
endforeach()

# Set-up and run-time warnings at the edges of the stability envelope (bench/stability,
# BENCHMARKS.md): the run goes on and the warning, naming the value and the limit, appears once
# on 1 and 2 ranks (name|script variables|message).
set(warning_cases
  "light_grain||Fix lb/imb: grain 1 has rho_p/rho_f = 0.5, below 1"
  "source_pressure_high||Fix lb/imb: source 0 (region hole) pressure 0.5 = 0.15 rho c_s^2 (rho c_s^2 = 3.333 = rho dx^2 / (3 dt_lb^2)) exceeds 0.1"
  "source_rate_high|-var q 2.0e-5 -var steps 20|Fix lb/imb: source 0 (region hole) mean pressure 0.3471 = 0.104 rho c_s^2 (rho c_s^2 = 3.333) at LB step 4 exceeds 0.1")
foreach(entry ${warning_cases})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 case)
  list(GET parts 1 variables)
  list(GET parts 2 message)
  separate_arguments(variables)
  add_expect_test(warning ${case} ${CMAKE_CURRENT_SOURCE_DIR}/warn/${case}.in "${message}"
                  ${CMAKE_CURRENT_SOURCE_DIR}/warn ${variables})
endforeach()

# Arguments read wrongly before: every number whole-token, finite and in range, counts checked
# before narrowing to int (bad/args.in with -var args "..."): name@arguments@message.
set(fluid "nu 1.0e-6 rho 1000 dt_lb 1.0e-3")
set(bad_arguments
  "number_not_a_number@dx 1-e4 ${fluid}@dx = 1-e4 is not a number"
  "number_trailing_text@dx 1.0e-4e3 ${fluid}@dx = 1.0e-4e3 is not a number"
  "number_nan@dx 1.0e-4 nu nan rho 1000 dt_lb 1.0e-3@nu = nan is not finite"
  "number_inf@dx 1.0e-4 nu 1.0e-6 rho inf dt_lb 1.0e-3@rho = inf is not finite"
  "count_overflow@dx 1.0e-4 ${fluid} guard 4294967297@guard N = 4294967297 does not fit in an int"
  "count_not_whole@dx 1.0e-4 ${fluid} vtk 2.5 post@vtk N = 2.5 is not a whole number"
  "lattice_too_large@dx 1.0e-12 ${fluid}@cells of dx = 1e-12, more than 1073741824"
  "tau_too_large@dx 1.0e-4 nu 1.0e30 rho 1000 dt_lb 1.0e-3@exceeds 1000: the collision"
  "face_unknown@dx 1.0e-4 ${fluid} bc xmid wall@bc face = xmid is not one of xlo, xhi"
  "remap_negative@dx 1.0e-4 ${fluid} remap_tolerance -1@remap_tolerance = -1 must be >= 0"
  "extent_outside_box@dx 1.0e-4 ${fluid} extent 0 4.0e-3 0 3.0e-3 0 0@extent y = [0, 0.003] is not inside the box [0, 0.002]"
  "extent_not_whole_cells@dx 1.0e-4 ${fluid} extent 0 4.0e-3 0.5e-3 1.75e-3 0 0@extent length 0.00125 along y is not a whole number of cells of dx = 0.0001 (12.5 cells)"
  "extent_partial_periodic@dx 1.0e-4 ${fluid} extent 1.0e-3 3.0e-3 0 2.0e-3 0 0@extent x = [0.001, 0.003] does not span the box [0, 0.004], which is periodic along x"
  "extent_empty@dx 1.0e-4 ${fluid} extent 0 4.0e-3 1.0e-3 1.0e-3 0 0@extent y = [0.001, 0.001] is empty")
foreach(entry ${bad_arguments})
  string(REPLACE "@" ";" parts "${entry}")
  list(GET parts 0 case)
  list(GET parts 1 arguments)
  list(GET parts 2 message)
  add_expect_test(error ${case} ${CMAKE_CURRENT_SOURCE_DIR}/bad/args.in "${message}"
                  ${CMAKE_CURRENT_SOURCE_DIR}/bad -var args "${arguments}")
endforeach()

# Whole-token number reading of our styles' arguments (no LIGGGHTS needed).
bplbm_add_gtest(checked_number_test SOURCES checked_number_test.cpp LABELS unit TIMEOUT 60)
target_include_directories(checked_number_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)

# Reliability regressions: the fluid follows gravity between runs, the guard stops a blow-up
# within its interval (1 and 2 ranks, JSON lines gravity_follows_run, guard_catches_blowup).
bplbm_add_gtest(fix_lb_imb_reliability SOURCES reliability_test.cpp LABELS unit TIMEOUT 300)
target_compile_definitions(fix_lb_imb_reliability PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/reliability"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
set_tests_properties(fix_lb_imb_reliability PROPERTIES PROCESSORS 2)

# Soak of a small coupled bonded run, 1e5 DEM steps on 1 and 2 ranks (JSON soak_mass_conservation).
bplbm_add_gtest(fix_lb_imb_soak SOURCES soak_test.cpp LABELS "validation;heavy;soak" TIMEOUT 1500)
target_compile_definitions(fix_lb_imb_soak PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/reliability"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
set_tests_properties(fix_lb_imb_soak PROPERTIES PROCESSORS 2)

# Only meaningful with a split: a grain wider than a subdomain.
add_test(NAME fix_lb_imb_error_grain_larger_than_subdomain_np2
         COMMAND ${PROJECT_SOURCE_DIR}/tests/liggghts/expect_error.sh --np 2
                 --mpiexec ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:bplbm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad/grain_larger_than_subdomain.in
                 "exceeds the narrowest subdomain 0.002 along x"
                 -var dir ${CMAKE_CURRENT_SOURCE_DIR}/bad)
set_tests_properties(fix_lb_imb_error_grain_larger_than_subdomain_np2 PROPERTIES LABELS unit
                     TIMEOUT 150 PROCESSORS 2)

# Only meaningful with a split: a subdomain beside the extent holds no lattice cell.
add_test(NAME fix_lb_imb_error_extent_misses_subdomain_np2
         COMMAND ${PROJECT_SOURCE_DIR}/tests/liggghts/expect_error.sh --np 2
                 --mpiexec ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:bplbm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad/extent_misses_subdomain.in
                 "processor 2 of 2 along y (subdomain 0.001 to 0.002) holds no cell of the lattice [0, 0.0008]: use fewer processors along y or a wider extent"
                 -var dir ${CMAKE_CURRENT_SOURCE_DIR}/bad)
set_tests_properties(fix_lb_imb_error_extent_misses_subdomain_np2 PROPERTIES LABELS unit
                     TIMEOUT 150 PROCESSORS 2)

# 3D settling sphere (ten Cate et al. 2002): heavier, labelled `heavy` (validate.sh --quick
# leaves it out).
bplbm_add_gtest(fix_lb_imb_ten_cate SOURCES ten_cate_test.cpp LABELS "validation;heavy"
                TIMEOUT 1800)
target_compile_definitions(fix_lb_imb_ten_cate PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_EXAMPLES="${FIX_EXAMPLES}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}")

# The hydraulic-fracture example (bpm/contact + fix lb/imb with a pressure source).
bplbm_add_gtest(fix_lb_imb_examples SOURCES examples_test.cpp LABELS example TIMEOUT 900)
target_compile_definitions(fix_lb_imb_examples PRIVATE
  BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPLBM_ROOT="${PROJECT_SOURCE_DIR}"
  BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
