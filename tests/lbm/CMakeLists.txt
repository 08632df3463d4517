# lbm_lib core (doc/lbm_core.md): unit tests of the building blocks and validation against
# analytic and published solutions. Each validation case prints one JSON line (tests/common/validation_result.hpp).
# The cases are sized for one core; ctest runs tests side by side on the 2-core machines, so they
# run single-threaded (Threads.* in lbm_core_test checks the threaded sweep against the serial one).
function(lbm_add_test name source label timeout)
  bplbm_add_gtest(${name} SOURCES ${source} LABELS ${label} LIBS lbm TIMEOUT ${timeout})
  set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

lbm_add_test(lbm_core_test core_test.cpp unit 120)
lbm_add_test(lbm_channel_test channel_test.cpp validation 300)
lbm_add_test(lbm_taylor_green_test taylor_green_test.cpp validation 300)
lbm_add_test(lbm_cavity_test cavity_test.cpp validation 600)
