# IMB cost: coupled vs plain kernel at 0/10/40% covered cells, mapping time vs particle count.
add_executable(imb_cover imb_cover.cpp)
target_include_directories(imb_cover PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(imb_cover PRIVATE lbm bplbm_flags)
