# lbm_lib core (issue 3): unit tests of the building blocks and validation against analytic and
# published solutions. Each validation case prints one JSON line (tests/common/validation_result.hpp).
bplbm_add_gtest(lbm_core_test SOURCES core_test.cpp LABELS unit LIBS lbm TIMEOUT 120)
bplbm_add_gtest(lbm_channel_test SOURCES channel_test.cpp LABELS validation LIBS lbm TIMEOUT 300)
