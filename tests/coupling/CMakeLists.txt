# lbm::CoupledFluid, the runtime facade fix lb/imb drives (lbm_lib only, no LIGGGHTS).
bplbm_add_gtest(coupled_fluid_test SOURCES coupled_fluid_test.cpp LABELS unit LIBS lbm)
