# Headless unit tests of studio units that know neither GL nor ImGui (built without the GUI too).
add_executable(test_file_browser test_file_browser.cpp ${PROJECT_SOURCE_DIR}/app/studio/file_browser.cpp)
target_include_directories(test_file_browser PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_file_browser PRIVATE GTest::gtest_main)
set_target_properties(test_file_browser PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(test_file_browser TEST_PREFIX "test_file_browser." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
