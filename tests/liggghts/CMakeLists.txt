# The bplbm executable: identical to Debian's liggghts on stock scripts, our styles registered.
set(BPLBM_EXAMPLES ${PROJECT_SOURCE_DIR}/examples)

# Same thermo output as `liggghts` on a stock granular script (3D insertion, Hertz + history, walls).
if(LIGGGHTS_EXECUTABLE)
  add_test(NAME bplbm_matches_liggghts_thermo
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/thermo_match.sh ${LIGGGHTS_EXECUTABLE}
                   $<TARGET_FILE:bplbm> $<TARGET_FILE:compare_numbers>
                   ${BPLBM_EXAMPLES}/granular_settling/in.settling
                   ${CMAKE_CURRENT_BINARY_DIR}/thermo_match)
  set_tests_properties(bplbm_matches_liggghts_thermo PROPERTIES LABELS "unit;example" TIMEOUT 300)
endif()

# `bplbm -h` lists LIGGGHTS's styles and then each of ours (parsed from styles.h).
add_test(NAME bplbm_help_lists_styles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/help_lists_styles.sh $<TARGET_FILE:bplbm>
                 ${PROJECT_SOURCE_DIR}/liggghts_fix/styles.h)
set_tests_properties(bplbm_help_lists_styles PROPERTIES LABELS unit TIMEOUT 60)

# Every *Style(...) line of liggghts_fix/ names a style without spaces that `bplbm -h` lists
# (LIGGGHTS's Make.sh registers in-tree builds from these lines).
add_test(NAME bplbm_help_lists_style_lines
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/style_lines_in_help.sh $<TARGET_FILE:bplbm>
                 ${PROJECT_SOURCE_DIR}/liggghts_fix bplbm)
set_tests_properties(bplbm_help_lists_style_lines PROPERTIES LABELS unit TIMEOUT 60)

# A wrong style name still gives LIGGGHTS's own error and a failing exit status.
add_test(NAME bplbm_unknown_style_error
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh $<TARGET_FILE:bplbm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/in.unknown_style "ERROR: Invalid pair style")
set_tests_properties(bplbm_unknown_style_error PROPERTIES LABELS unit TIMEOUT 60)

# Every bplbm style used in one script, before and after `clear`, on 1 and 2 ranks.
foreach(np 1 2)
  add_test(NAME bplbm_registration_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np ${np}
                   $<TARGET_FILE:bplbm> -in ${CMAKE_CURRENT_SOURCE_DIR}/in.registration
                   -log none -var np ${np})
  set_tests_properties(bplbm_registration_np${np} PROPERTIES
    LABELS "unit;mpi" TIMEOUT 120 PROCESSORS ${np}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PASS_REGULAR_EXPRESSION "registration: all styles ran after clear"
    FAIL_REGULAR_EXPRESSION "ERROR")
endforeach()

# patches/README.md's in-tree route: Debian's LIGGGHTS source package (or $BPLBM_LIGGGHTS_TREE)
# + patches/install_into.sh + `make bplbm`, thermo identical to bplbm's on 1 and 2 ranks.
# Builds all of LIGGGHTS (an hour on 2 busy cores without ccache): label `intree`, which
# scripts/run_tests.sh leaves out unless asked for; scripts/validate.sh (not --quick) runs it.
add_test(NAME liggghts_in_tree_build
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_tree_build.sh $<TARGET_FILE:bplbm>
                 $<TARGET_FILE:compare_numbers> ${MPIEXEC_EXECUTABLE}
                 ${CMAKE_CURRENT_BINARY_DIR}/in_tree_build)
set_tests_properties(liggghts_in_tree_build PROPERTIES
  LABELS "validation;heavy;intree" TIMEOUT 7200 PROCESSORS 2 RUN_SERIAL ON)
