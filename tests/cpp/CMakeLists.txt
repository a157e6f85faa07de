find_package(GTest REQUIRED)

file(GLOB _acoga_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(acoga_tests ${_acoga_test_sources})
target_link_libraries(acoga_tests PRIVATE acoga GTest::gtest GTest::gtest_main)
# acoga-bench's option parsing and case selection are headers, tested here.
target_include_directories(acoga_tests PRIVATE "${PROJECT_SOURCE_DIR}/bench")
include(GoogleTest)
# Listing the tests takes well under a second; the limit guards against a hang only, also for a
# sanitizer build on a loaded machine. The tests find the repository's maps (the benchmark maps
# among them) through ACOGA_SOURCE_DIR in their environment (tests/cpp/test_support.hpp).
gtest_discover_tests(acoga_tests DISCOVERY_TIMEOUT 600 PROPERTIES ENVIRONMENT "ACOGA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
