# lbm_lib output and restart: VTK files read back with VTK's readers, checkpoints.
# Each executable runs once as a plain process and again under mpirun on 2 and 4 ranks.
function(bplbm_add_io_test name)
  bplbm_add_gtest(${name} SOURCES ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/../mpi/mpi_gtest_main.cpp
                  LABELS unit LIBS lbm ${BPLBM_IO_TEST_LIBS})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(NOT BPLBM_WITH_MPI)
    return()
  endif()
  foreach(np 2 4)
    add_test(NAME ${name}_np${np} COMMAND ${BPLBM_MPIEXEC} -np ${np} -x OMP_NUM_THREADS=1
                                          $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_np${np} PROPERTIES LABELS "mpi" TIMEOUT 300 PROCESSORS 2
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                         ENVIRONMENT "BPLBM_TEST=${name}_np${np}")
  endforeach()
endfunction()

bplbm_add_io_test(io_checkpoint_test checkpoint_test.cpp)
if(BPLBM_WITH_VTK)
  set(BPLBM_IO_TEST_LIBS VTK::IOXML VTK::CommonDataModel)
  bplbm_add_io_test(io_vtk_test vtk_writer_test.cpp)
endif()
