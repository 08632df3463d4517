# LIGGGHTS styles of bplbm and the bplbm executable.
file(GLOB BPLBM_STYLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_*.cpp)
list(REMOVE_ITEM BPLBM_STYLE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bplbm_main.cpp)

add_library(liggghts_styles STATIC ${BPLBM_STYLE_SOURCES})
target_include_directories(liggghts_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# LIGGGHTS's own headers are not -Wextra clean: include them as system headers.
target_include_directories(liggghts_styles SYSTEM PUBLIC ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(liggghts_styles PUBLIC ${LIGGGHTS_LIBRARY} MPI::MPI_CXX lbm
                                      PRIVATE bplbm_flags)
if(BPLBM_WITH_VTK)  # fix bpm/bond's .vtp/.pvd output (bpm_vtk.cpp)
  target_link_libraries(liggghts_styles PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                                                VTK::IOXMLParser)
endif()
set_target_properties(liggghts_styles PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(bplbm bplbm_main.cpp)
target_link_libraries(bplbm PRIVATE liggghts_styles bplbm_flags ${CMAKE_DL_LIBS})
set_target_properties(bplbm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
