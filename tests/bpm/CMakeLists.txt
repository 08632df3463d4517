# Tests of pair_style bpm/contact, fix bpm/bond and compute bpm/bond (doc/pair_bpm_contact.txt).
# Unit tests call the force law (liggghts_fix/bpm_force_law.h) and the pair evaluation
# (bpm_contact.h) directly; the others run the
# bplbm executable on the scripts in inputs/ and check what it writes.
bplbm_add_gtest(bpm_force_law_test SOURCES force_law_test.cpp LABELS unit TIMEOUT 60)
target_include_directories(bpm_force_law_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)
bplbm_add_gtest(bpm_bond_store_unit_test LABELS unit TIMEOUT 60
                SOURCES bond_store_unit_test.cpp ${PROJECT_SOURCE_DIR}/liggghts_fix/bpm_bond_store.cpp)
target_include_directories(bpm_bond_store_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)
bplbm_add_gtest(bpm_contact_unit_test LABELS unit TIMEOUT 60
                SOURCES contact_unit_test.cpp ${PROJECT_SOURCE_DIR}/liggghts_fix/bpm_bond_store.cpp)
target_include_directories(bpm_contact_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)
bplbm_add_gtest(bpm_cracks_unit_test LABELS unit TIMEOUT 60
                SOURCES cracks_unit_test.cpp ${PROJECT_SOURCE_DIR}/liggghts_fix/bpm_cracks.cpp)
target_include_directories(bpm_cracks_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)
bplbm_add_gtest(bpm_elastic_analysis_unit_test SOURCES elastic_analysis_unit_test.cpp LABELS unit
                TIMEOUT 60)
if(BPLBM_WITH_VTK)
  bplbm_add_gtest(bpm_vtk_unit_test LABELS unit TIMEOUT 60
                  SOURCES vtk_unit_test.cpp ${PROJECT_SOURCE_DIR}/liggghts_fix/bpm_vtk.cpp
                  LIBS lbm VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser)
  target_include_directories(bpm_vtk_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix)
endif()

if(NOT TARGET bplbm)  # configured with -DBPLBM_WITH_LIGGGHTS=OFF
  return()
endif()

# bpm_add_run_test(NAME SOURCE LABELS...): a GoogleTest executable that drives bplbm.
function(bpm_add_run_test name source)
  bplbm_add_gtest(${name} SOURCES ${source} LABELS ${ARGN} TIMEOUT 300)
  target_compile_definitions(${name} PRIVATE
    BPLBM_BINARY="$<TARGET_FILE:bplbm>" BPM_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs"
    BPLBM_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/${name}.d" BPLBM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(${name} bplbm)
endfunction()

bpm_add_run_test(bpm_two_particle_test two_particle_test.cpp validation)
bpm_add_run_test(bpm_mpi_restart_test mpi_restart_test.cpp mpi validation)
set_tests_properties(bpm_mpi_restart_test PROPERTIES PROCESSORS 2)
target_link_libraries(bpm_mpi_restart_test PRIVATE VTK::CommonDataModel VTK::IOXML)
bpm_add_run_test(bpm_cracks_test cracks_test.cpp mpi)
set_tests_properties(bpm_cracks_test PROPERTIES PROCESSORS 2)
bpm_add_run_test(bpm_love_weber_test love_weber_test.cpp mpi validation)
set_tests_properties(bpm_love_weber_test PROPERTIES PROCESSORS 2)
bpm_add_run_test(bpm_elastic_test elastic_test.cpp validation)
bpm_add_run_test(bpm_elastic3d_test elastic3d_test.cpp validation)
target_compile_definitions(bpm_elastic3d_test PRIVATE
                           BPM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples/bpm")
bpm_add_run_test(bpm_bond_store_test bond_store_test.cpp unit)
bpm_add_run_test(bpm_brazilian_test brazilian_test.cpp validation)
target_link_libraries(bpm_brazilian_test PRIVATE VTK::CommonDataModel VTK::IOXML)
bpm_add_run_test(bpm_damping_test damping_test.cpp validation)

# The examples of examples/bpm run and write their ParaView output.
set(BPM_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/bpm)
add_test(NAME bpm_example_brazilian
         COMMAND sh -c "rm -rf brazilian && mkdir brazilian && cd brazilian && \
                        '$<TARGET_FILE:bplbm>' -in '${BPM_EXAMPLES}/in.brazilian' > log.txt && \
                        test -s post/cracks.pvd && test -s post/cracks_3000.vtp && test -s post/bonds.pvd && \
                        test -s post/bonds_3000.vtp && test -s post/grains.pvd && \
                        test -s post/grains_3000.vtp && test -s post/disc_3000.vtp"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME bpm_example_bonded_sample
         COMMAND sh -c "rm -rf bonded_sample && mkdir bonded_sample && cd bonded_sample && \
                        '$<TARGET_FILE:bplbm>' -in '${BPM_EXAMPLES}/in.bonded_sample' \
                        -var nbond 3000 -var nsteps 4000 > log.txt && test -s post/sample_4000.vtp"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bpm_example_brazilian bpm_example_bonded_sample PROPERTIES
                     LABELS example TIMEOUT 300)
