# Immersed moving boundary (lbm_lib/include/lbm/imb): geometry unit tests and validation cases.
bplbm_add_gtest(imb_solid_fraction SOURCES solid_fraction_test.cpp LABELS validation LIBS lbm)
bplbm_add_gtest(imb_periodic SOURCES imb_periodic_test.cpp LABELS validation LIBS lbm TIMEOUT 300)
set_property(TEST imb_periodic APPEND PROPERTY ENVIRONMENT OMP_NUM_THREADS=1)
bplbm_add_gtest(imb_couette SOURCES imb_couette_test.cpp LABELS validation LIBS lbm TIMEOUT 300)
set_property(TEST imb_couette APPEND PROPERTY ENVIRONMENT OMP_NUM_THREADS=1)
bplbm_add_gtest(imb_zick_homsy SOURCES imb_zick_homsy_test.cpp LABELS validation LIBS lbm TIMEOUT 300)
set_property(TEST imb_zick_homsy APPEND PROPERTY ENVIRONMENT OMP_NUM_THREADS=1)
