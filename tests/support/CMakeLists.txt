add_library(evermap_test_support STATIC test_files.cpp)
target_include_directories(evermap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(evermap_test_support PRIVATE
  EVERMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EVERMAP_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_compile_options(evermap_test_support PRIVATE ${EVERMAP_WARNINGS})
target_link_libraries(evermap_test_support PUBLIC ZLIB::ZLIB)
add_library(evermap::test_support ALIAS evermap_test_support)
